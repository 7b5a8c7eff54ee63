# The benchmark's evaluation (docs/benchmark.md): splits (generated and real
# cases), the PA / PP / SR metrics against ground truth, the runner that
# places every case with every pipeline, and the report. `gopla bench` drives it.
file(GLOB GOPLA_EVALUATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gopla_evaluation SHARED ${GOPLA_EVALUATION_SOURCES})
add_library(gopla::evaluation ALIAS gopla_evaluation)
set_target_properties(gopla_evaluation PROPERTIES EXPORT_NAME evaluation
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(gopla_evaluation PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(gopla_evaluation PUBLIC gopla::geometry gopla::place
  PRIVATE gopla::datagen nlohmann_json::nlohmann_json yaml-cpp spdlog::spdlog)

install(TARGETS gopla_evaluation EXPORT goplaTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
