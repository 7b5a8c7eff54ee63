# Sequential arrangement (gopla::arrange, gopla arrange) and reference-scene
# goals (translator `reference`, gopla place --reference) on rendered layouts.
add_executable(gopla-test-placement-arrange test_arrange.cpp test_reference.cpp test_arrange_command.cpp
  test_scene_insertion.cpp arrange_support.cpp)
target_link_libraries(gopla-test-placement-arrange PRIVATE gopla::place gopla::geometry gopla::datagen
  nlohmann_json::nlohmann_json GTest::gtest_main)
target_include_directories(gopla-test-placement-arrange PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
target_compile_definitions(gopla-test-placement-arrange PRIVATE
  GOPLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GOPLA_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/gopla/plugins"
  GOPLA_BIN="$<TARGET_FILE:gopla>")
add_dependencies(gopla-test-placement-arrange gopla gopla_plugin_gt_instances gopla_plugin_rule_based
  gopla_plugin_reference gopla_plugin_relation_field gopla_plugin_sampling gopla_plugin_affordance_sampler
  gopla_plugin_affordance gopla_plugin_tsdf_collision gopla_plugin_support gopla_plugin_workspace)
set_property(DIRECTORY APPEND PROPERTY LABELS placement arrange)
gtest_discover_tests(gopla-test-placement-arrange TEST_PREFIX "placement.arrange." DISCOVERY_MODE PRE_TEST
  PROPERTIES TIMEOUT 300)
