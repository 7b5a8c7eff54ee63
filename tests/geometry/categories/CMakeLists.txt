add_executable(test_categories test_categories.cpp)
target_link_libraries(test_categories PRIVATE gopla::geometry GTest::gtest_main nlohmann_json::nlohmann_json yaml-cpp)
target_compile_definitions(test_categories PRIVATE GOPLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# At test time, not build time: listing under a loaded build timed out.
gtest_discover_tests(test_categories DISCOVERY_MODE PRE_TEST PROPERTIES LABELS geometry)
target_include_directories(test_categories PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
