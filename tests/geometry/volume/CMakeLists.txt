# TSDF volumes and collision checks: analytic answers (sphere, box, plane,
# touching / overlapping / separated boxes) and finite-difference gradients.
# One program; ctest names: geometry.volume.<Suite>.<Test>.
file(GLOB GOPLA_VOLUME_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(gopla-test-geometry-volume ${GOPLA_VOLUME_TEST_SOURCES})
target_link_libraries(gopla-test-geometry-volume PRIVATE gopla::geometry GTest::gtest_main)
target_compile_definitions(gopla-test-geometry-volume PRIVATE GOPLA_SHARED_DATA="${GOPLA_SHARED_DATA}")
gtest_discover_tests(gopla-test-geometry-volume TEST_PREFIX "geometry.volume." DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS geometry TIMEOUT 120)
