# The cost terms (plugins/cost): affordance, tsdf_collision, support and workspace,
# made by their factories with their declared defaults and prepared on a
# rendered desk (the fixture of ../mapper): gradients against central
# differences, zero and positive regions, reductions, the weights a planner
# applies. ctest names: placement.cost.<Suite>.<Test>.
file(GLOB GOPLA_COST_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(gopla-test-placement-cost ${GOPLA_COST_TEST_SOURCES})
target_link_libraries(gopla-test-placement-cost PRIVATE gopla-test-placement-stage-fixture GTest::gtest_main)
# Labels as a directory property: CMake 3.25's gtest_discover_tests splits a
# list given in PROPERTIES.
set_property(DIRECTORY APPEND PROPERTY LABELS placement cost)
gtest_discover_tests(gopla-test-placement-cost TEST_PREFIX "placement.cost." DISCOVERY_MODE PRE_TEST
  PROPERTIES TIMEOUT 120)
