# gopla dataset stats / show as a user runs them (apps/gopla/cmd_dataset.cpp):
# a tiny data set is generated once by the built `gopla datagen`, then the
# reports are checked against the samples' own files, and bad input is refused.
# ctest names: datagen.dataset_cli.<Suite>.<Test>.
add_executable(gopla-test-datagen-dataset-cli test_dataset_cli.cpp)
target_link_libraries(gopla-test-datagen-dataset-cli PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
target_include_directories(gopla-test-datagen-dataset-cli PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
target_compile_definitions(gopla-test-datagen-dataset-cli PRIVATE
  GOPLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GOPLA_BIN="$<TARGET_FILE:gopla>")
add_dependencies(gopla-test-datagen-dataset-cli gopla gopla_plugin_demonstrations gopla_plugin_genetic
  gopla_plugin_assets gopla_plugin_refine_collisions gopla_plugin_orbit_camera gopla_plugin_placement_labels)
gtest_discover_tests(gopla-test-datagen-dataset-cli TEST_PREFIX "datagen.dataset_cli." DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS datagen TIMEOUT 300)
