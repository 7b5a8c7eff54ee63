# The planners (plugins/planner): sampling and affordance_sampler run alone
# through the single-stage runner on rendered table tops (the fixture of
# ../mapper): ranking, independent re-validation of the chosen pose, seeds,
# hypotheses/keep, refinement, and the infeasible answers; the baselines
# box_sampler and random_free, exact_check: false, and the baseline and
# ablation pipeline files (test_baselines.cpp).
# ctest names: placement.planner.<Suite>.<Test>.
file(GLOB GOPLA_PLANNER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(gopla-test-placement-planner ${GOPLA_PLANNER_TEST_SOURCES})
target_link_libraries(gopla-test-placement-planner PRIVATE gopla-test-placement-stage-fixture GTest::gtest_main)
# The baselines, and the plugins of the pipeline files test_baselines.cpp loads.
add_dependencies(gopla-test-placement-planner gopla_plugin_box_sampler gopla_plugin_random_free
  gopla_plugin_rule_based)
# Labels as a directory property: CMake 3.25's gtest_discover_tests splits a
# list given in PROPERTIES.
set_property(DIRECTORY APPEND PROPERTY LABELS placement planner)
gtest_discover_tests(gopla-test-placement-planner TEST_PREFIX "placement.planner." DISCOVERY_MODE PRE_TEST
  PROPERTIES TIMEOUT 120)
