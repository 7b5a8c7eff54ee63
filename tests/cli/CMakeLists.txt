# Tests of the gopla command as a user runs it, and of the checked-in
# pipelines and schema. They run the built binary; nothing is mocked.
add_executable(test_cli test_cli.cpp)
target_link_libraries(test_cli PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json yaml-cpp)
target_compile_definitions(test_cli PRIVATE
  GOPLA_BIN="$<TARGET_FILE:gopla>"
  GOPLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GOPLA_NOT_A_PLUGIN="$<TARGET_FILE:gopla_types>")
add_dependencies(test_cli gopla gopla_plugin_examples)
gtest_discover_tests(test_cli PROPERTIES LABELS cli)
target_include_directories(test_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
