add_executable(gopla
  gopla/main.cpp
  gopla/common.cpp
  gopla/cmd_plugins.cpp
  gopla/cmd_schema.cpp
  gopla/cmd_validate.cpp
  gopla/cmd_run.cpp
  gopla/cmd_place.cpp
  gopla/cmd_demo.cpp
  gopla/place_report.cpp
  gopla/cmd_mesh.cpp
  gopla/cmd_scene.cpp)
target_compile_definitions(gopla PRIVATE GOPLA_VERSION="${PROJECT_VERSION}" GOPLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
target_link_libraries(gopla PRIVATE gopla::stages gopla::geometry gopla::place gopla::plugin_common
  opencv_core opencv_imgproc opencv_imgcodecs CLI11::CLI11 spdlog::spdlog)
install(TARGETS gopla EXPORT goplaTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
