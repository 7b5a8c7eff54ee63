# The learned stages' library (libtorch, CPU): PointNet++ and Perceiver blocks,
# the category encoder, the diffusion schedule, the affordance and pose models,
# checkpoints and the training loop of `gopla train`. Its public headers are
# plain C++ (pimpl): only this library's own sources and the nn tests include
# libtorch, through one precompiled header, so the plugins and the command
# that use it build as fast as any other.
file(GLOB GOPLA_NN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
gopla_add_library(nn SOURCES ${GOPLA_NN_SOURCES})
target_include_directories(gopla_nn PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(gopla_nn PUBLIC gopla::types gopla::kernel nlohmann_json::nlohmann_json
  PRIVATE gopla::geometry gopla::datagen ${TORCH_LIBRARIES} spdlog::spdlog)
target_compile_options(gopla_nn PRIVATE ${TORCH_CXX_FLAGS})
target_compile_definitions(gopla_nn PRIVATE GOPLA_VERSION="${PROJECT_VERSION}")
target_precompile_headers(gopla_nn PRIVATE <torch/torch.h>)
