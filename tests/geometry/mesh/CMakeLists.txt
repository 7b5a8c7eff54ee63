# Meshes (I/O, surface sampling, the procedural library, mesh folders),
# ray-cast rendering and the depth-noise model: analytic answers and the YCB
# scans (skipped with a message where GOPLA_SHARED_DATA is absent).
# One program; ctest names: geometry.mesh.<Suite>.<Test>.
file(GLOB GOPLA_MESH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(gopla-test-geometry-mesh ${GOPLA_MESH_TEST_SOURCES})
target_link_libraries(gopla-test-geometry-mesh PRIVATE gopla::geometry GTest::gtest_main yaml-cpp)
target_compile_definitions(gopla-test-geometry-mesh PRIVATE GOPLA_SHARED_DATA="${GOPLA_SHARED_DATA}"
  GOPLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(gopla-test-geometry-mesh TEST_PREFIX "geometry.mesh." DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS geometry TIMEOUT 120)
