# The data-generation pipelines end to end (pipelines/datagen/*.yaml through
# generate_dataset and the gopla datagen command): determinism, resume after a
# killed run, shards and their merged index, collision-free scenes by an
# independent FCL check, relations that agree with the geometry, D1/D2, bad input.
add_executable(gopla-test-datagen-pipeline test_generate.cpp test_datagen_command.cpp dataset_support.cpp)
target_link_libraries(gopla-test-datagen-pipeline PRIVATE gopla::datagen gopla::stages nlohmann_json::nlohmann_json
  GTest::gtest_main)
target_include_directories(gopla-test-datagen-pipeline PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
target_compile_definitions(gopla-test-datagen-pipeline PRIVATE
  GOPLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GOPLA_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/gopla/plugins"
  GOPLA_BIN="$<TARGET_FILE:gopla>"
  GOPLA_MPI_BUILT=$<BOOL:${GOPLA_MPI_BUILT}>)
add_dependencies(gopla-test-datagen-pipeline gopla gopla_plugin_demonstrations gopla_plugin_random_clutter
  gopla_plugin_genetic gopla_plugin_assets gopla_plugin_refine_collisions gopla_plugin_orbit_camera
  gopla_plugin_placement_labels)
gtest_discover_tests(gopla-test-datagen-pipeline TEST_PREFIX "datagen.pipeline." DISCOVERY_MODE PRE_TEST
  PROPERTIES TIMEOUT 300)
