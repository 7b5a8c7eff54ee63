# The placement domain the stages share: the object being placed and its
# model, the observed scene behind the detections, resting heights, placement
# hypotheses and the exact validation of a chosen pose. Used by the plugins,
# the CLI and the tests; it knows the stage interfaces, not the kernel's graph.
find_package(NLopt REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core)
file(GLOB GOPLA_PLACEMENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
gopla_add_library(placement SOURCES ${GOPLA_PLACEMENT_SOURCES})
target_link_libraries(gopla_placement PUBLIC gopla::stages gopla::geometry PRIVATE opencv_core NLopt::nlopt)
