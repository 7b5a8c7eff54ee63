# The offline pipeline end to end: rendered layouts with known answers (every
# relation, on, between, a crowded desk, an object too big, an anchor that is
# not there) and every real mOSD frame (a YCB mug and a procedural book next to
# a named instance, checked against the real cloud); the gopla place command;
# T_CO as the pose of the mesh file's own frame (test_object_frame); frames
# held in memory (test_in_memory).
add_executable(gopla-test-placement-e2e test_synthetic.cpp test_real.cpp test_place_command.cpp test_object_frame.cpp
  test_in_memory.cpp e2e_support.cpp)
target_link_libraries(gopla-test-placement-e2e PRIVATE gopla::place gopla::geometry gopla::placement nlohmann_json::nlohmann_json
  yaml-cpp GTest::gtest_main)
target_compile_definitions(gopla-test-placement-e2e PRIVATE
  GOPLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GOPLA_SHARED_DATA="${GOPLA_SHARED_DATA}"
  GOPLA_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/gopla/plugins"
  GOPLA_BIN="$<TARGET_FILE:gopla>")
add_dependencies(gopla-test-placement-e2e gopla gopla_plugin_gt_instances gopla_plugin_rule_based
  gopla_plugin_relation_field gopla_plugin_sampling gopla_plugin_affordance_sampler gopla_plugin_affordance
  gopla_plugin_tsdf_collision gopla_plugin_support gopla_plugin_workspace gopla_plugin_euclidean_clusters)
set_property(DIRECTORY APPEND PROPERTY LABELS placement end_to_end)
gtest_discover_tests(gopla-test-placement-e2e TEST_PREFIX "placement.e2e." DISCOVERY_MODE PRE_TEST
  PROPERTIES TIMEOUT 300)
target_include_directories(gopla-test-placement-e2e PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
