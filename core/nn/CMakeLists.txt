# The learned stages' library (libtorch, CPU): PointNet++ and Perceiver blocks,
# the category encoder, the diffusion schedule, the affordance and pose models,
# checkpoints and the training loop of `gopla train`. Its public headers are
# plain C++ (pimpl): only this library's own sources and the nn tests include
# libtorch, through one precompiled header, so the plugins and the command
# that use it build as fast as any other.
file(GLOB GOPLA_NN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gopla_nn SHARED ${GOPLA_NN_SOURCES})
add_library(gopla::nn ALIAS gopla_nn)
set_target_properties(gopla_nn PROPERTIES EXPORT_NAME nn
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(gopla_nn PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(gopla_nn PUBLIC gopla::types gopla::kernel nlohmann_json::nlohmann_json
  PRIVATE gopla::geometry gopla::datagen ${TORCH_LIBRARIES} spdlog::spdlog)
target_compile_options(gopla_nn PRIVATE ${TORCH_CXX_FLAGS})
target_compile_definitions(gopla_nn PRIVATE GOPLA_VERSION="${PROJECT_VERSION}")
target_precompile_headers(gopla_nn PRIVATE <torch/torch.h>)

install(TARGETS gopla_nn EXPORT goplaTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
