# What the placement plugins share: the object being placed, the observed
# scene behind the detections, resting heights, the exact validation of the
# chosen pose. A static library (position independent) linked into each plugin.
file(GLOB GOPLA_PLUGIN_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gopla_plugin_common STATIC ${GOPLA_PLUGIN_COMMON_SOURCES})
add_library(gopla::plugin_common ALIAS gopla_plugin_common)
set_target_properties(gopla_plugin_common PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(gopla_plugin_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(OpenCV REQUIRED COMPONENTS core)
target_link_libraries(gopla_plugin_common PUBLIC gopla::stages gopla::geometry PRIVATE opencv_core NLopt::nlopt)
