# The learned stages (plugins/mapper/perceiver, plugins/planner/diffusion) run
# alone through the single-stage runner with small randomly initialised models
# of core/nn saved by the tests themselves (the shipped checkpoints are not
# needed), and the learned pipeline and its ablations (pipelines/gopla.yaml,
# pipelines/ablations/learned_*.yaml). Only with libtorch (target gopla_nn).
# ctest name: placement.learned (the gtest output names each test).
if(NOT TARGET gopla_nn)
  return()
endif()
file(GLOB GOPLA_LEARNED_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(gopla-test-placement-learned ${GOPLA_LEARNED_TEST_SOURCES} learned_fixture.cpp)
# The stage fixture of ../mapper; placement_checks.hpp of ../planner.
target_include_directories(gopla-test-placement-learned PRIVATE ${PROJECT_SOURCE_DIR}/tests/placement/planner
  ${PROJECT_SOURCE_DIR}/tests/common)
target_link_libraries(gopla-test-placement-learned PRIVATE gopla-test-placement-stage-fixture gopla::nn
  GTest::gtest_main)
target_compile_definitions(gopla-test-placement-learned PRIVATE GOPLA_BIN="$<TARGET_FILE:gopla>")
add_dependencies(gopla-test-placement-learned gopla gopla_plugin_perceiver gopla_plugin_diffusion
  gopla_plugin_rule_based)
# Labels as a directory property (they reach the test below).
set_property(DIRECTORY APPEND PROPERTY LABELS placement learned)
# One ctest entry for the whole program, not one per test: each process loads
# libtorch and saves its small checkpoints first, which cost more than most of
# its tests (19 processes took 31 s of CI's 2 cores; one takes about 5 s).
add_test(NAME placement.learned COMMAND gopla-test-placement-learned)
set_tests_properties(placement.learned PROPERTIES TIMEOUT 300)
