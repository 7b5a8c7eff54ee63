# What the scene-reading detectors share: Scene with instance ids -> Detections
# (footprint boxes, colour names, support extent). A static library (position
# independent) linked into each detector plugin and into the detector tests.
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
file(GLOB GOPLA_DETECTOR_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gopla_detector_common STATIC ${GOPLA_DETECTOR_COMMON_SOURCES})
add_library(gopla::detector_common ALIAS gopla_detector_common)
set_target_properties(gopla_detector_common PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(gopla_detector_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gopla_detector_common PUBLIC gopla::stages gopla::geometry PRIVATE opencv_core opencv_imgproc)
