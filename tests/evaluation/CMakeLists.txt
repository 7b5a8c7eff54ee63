# The benchmark (core/evaluation, docs/benchmark.md): the metrics on hand-made
# cases, the ground truth of layouts and real-like clouds, the rates, and
# `gopla bench` run as a user runs it on a few cases per split.
# ctest names: evaluation.<Suite>.<Test>.
set_property(DIRECTORY APPEND PROPERTY LABELS evaluation)
add_executable(gopla-test-evaluation test_metrics.cpp test_plausibility.cpp test_ground_truth.cpp test_real_cases.cpp
  test_segmentation.cpp test_recognition.cpp test_colour_naming.cpp)
target_link_libraries(gopla-test-evaluation PRIVATE gopla::evaluation GTest::gtest_main)
target_include_directories(gopla-test-evaluation PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
# test_real_cases: data/bench/real.yaml against the frames in GOPLA_SHARED_DATA.
target_compile_definitions(gopla-test-evaluation PRIVATE GOPLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GOPLA_SHARED_DATA="${GOPLA_SHARED_DATA}")
gtest_discover_tests(gopla-test-evaluation TEST_PREFIX "evaluation." DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 120)

add_executable(gopla-test-bench-cli test_bench_cli.cpp)
target_link_libraries(gopla-test-bench-cli PRIVATE gopla::evaluation nlohmann_json::nlohmann_json GTest::gtest_main)
target_include_directories(gopla-test-bench-cli PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
target_compile_definitions(gopla-test-bench-cli PRIVATE GOPLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GOPLA_BIN="$<TARGET_FILE:gopla>" GOPLA_SHARED_DATA="${GOPLA_SHARED_DATA}")
# The pipelines run: the offline method, the box baseline, the split generators.
add_dependencies(gopla-test-bench-cli gopla gopla_plugin_gt_instances gopla_plugin_rule_based
  gopla_plugin_relation_field gopla_plugin_sampling gopla_plugin_box_sampler gopla_plugin_affordance
  gopla_plugin_tsdf_collision gopla_plugin_support gopla_plugin_workspace gopla_plugin_density
  gopla_plugin_demonstrations gopla_plugin_genetic gopla_plugin_assets gopla_plugin_refine_collisions
  gopla_plugin_orbit_camera gopla_plugin_placement_labels)
gtest_discover_tests(gopla-test-bench-cli TEST_PREFIX "evaluation." DISCOVERY_MODE PRE_TEST
  PROPERTIES TIMEOUT 300)
