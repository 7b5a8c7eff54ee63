# The detector plugins (plugins/detector): gt_instances and euclidean_clusters
# loaded by path and run alone through the single-stage runner, on the real
# mOSD frames (skipped with a message where GOPLA_SHARED_DATA is absent), on a
# rendered scene with known answers, and on bad input; the shared builder's
# colour names and footprint boxes directly. ctest names: placement.detector.<Suite>.<Test>.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
file(GLOB GOPLA_DETECTOR_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(gopla-test-placement-detector ${GOPLA_DETECTOR_TEST_SOURCES})
target_link_libraries(gopla-test-placement-detector PRIVATE gopla::detector_common gopla::geometry gopla::kernel
  opencv_core opencv_imgcodecs GTest::gtest_main)
target_compile_definitions(gopla-test-placement-detector PRIVATE
  GOPLA_SHARED_DATA="${GOPLA_SHARED_DATA}" GOPLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GOPLA_GT_INSTANCES_PLUGIN="$<TARGET_FILE:gopla_plugin_gt_instances>"
  GOPLA_EUCLIDEAN_CLUSTERS_PLUGIN="$<TARGET_FILE:gopla_plugin_euclidean_clusters>")
add_dependencies(gopla-test-placement-detector gopla_plugin_gt_instances gopla_plugin_euclidean_clusters)
# Labels as a directory property: CMake 3.25's gtest_discover_tests splits a
# list given in PROPERTIES ("LABELS placement;detector" makes `detector` a property name).
set_property(DIRECTORY APPEND PROPERTY LABELS placement detector)
gtest_discover_tests(gopla-test-placement-detector TEST_PREFIX "placement.detector." DISCOVERY_MODE PRE_TEST
  PROPERTIES TIMEOUT 120)
