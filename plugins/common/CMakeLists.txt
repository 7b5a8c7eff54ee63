# What the placement plugins share: the object being placed, the observed
# scene behind the detections, resting heights, the exact validation of the
# chosen pose. A shared library, so that its caches (the object model of a
# run) are one per process, not one per plugin.
file(GLOB GOPLA_PLUGIN_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gopla_plugin_common SHARED ${GOPLA_PLUGIN_COMMON_SOURCES})
add_library(gopla::plugin_common ALIAS gopla_plugin_common)
set_target_properties(gopla_plugin_common PROPERTIES EXPORT_NAME plugin_common
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(gopla_plugin_common PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
find_package(OpenCV REQUIRED COMPONENTS core)
target_link_libraries(gopla_plugin_common PUBLIC gopla::stages gopla::geometry PRIVATE opencv_core NLopt::nlopt)
install(TARGETS gopla_plugin_common EXPORT goplaTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
