# The benchmark's evaluation (docs/benchmark.md): splits (generated and real
# cases), the PA / PP / SR metrics against ground truth, the runner that
# places every case with every pipeline, and the report. `gopla bench` drives it.
file(GLOB GOPLA_EVALUATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
gopla_add_library(evaluation SOURCES ${GOPLA_EVALUATION_SOURCES})
target_link_libraries(gopla_evaluation PUBLIC gopla::geometry gopla::place
  PRIVATE gopla::datagen nlohmann_json::nlohmann_json yaml-cpp spdlog::spdlog)
