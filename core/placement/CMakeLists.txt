# The placement domain the stages share: the object being placed and its
# model, the observed scene behind the detections, resting heights, placement
# hypotheses and the exact validation of a chosen pose. Used by the plugins,
# the CLI and the tests; it knows the stage interfaces, not the kernel's graph.
find_package(NLopt REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core)
file(GLOB GOPLA_PLACEMENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gopla_placement SHARED ${GOPLA_PLACEMENT_SOURCES})
add_library(gopla::placement ALIAS gopla_placement)
set_target_properties(gopla_placement PROPERTIES EXPORT_NAME placement
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(gopla_placement PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(gopla_placement PUBLIC gopla::stages gopla::geometry PRIVATE opencv_core NLopt::nlopt)
install(TARGETS gopla_placement EXPORT goplaTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
