# The HTTP plugins (translator openai, detector http_open_vocab) against a
# loopback server inside the test (cpp-httplib) that speaks Chat Completions
# and the detector protocol; plugins loaded by path and run alone through the
# single-stage runner; the shared HTTP client (plugins/http) directly.
# ctest names: placement.llm.<Suite>.<Test>.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
find_package(Threads REQUIRED)
# Debian's cpp-httplib is a compiled library: its pkg-config file gives the
# library and the feature macros it was built with (they shape its classes).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
add_executable(gopla-test-placement-llm test_openai.cpp test_http_open_vocab.cpp test_http_client.cpp)
target_link_libraries(gopla-test-placement-llm PRIVATE gopla::http_client gopla::geometry gopla::stages
  opencv_core opencv_imgcodecs PkgConfig::CPP_HTTPLIB Threads::Threads GTest::gtest_main)
target_compile_definitions(gopla-test-placement-llm PRIVATE
  GOPLA_OPENAI_PLUGIN="$<TARGET_FILE:gopla_plugin_openai>"
  GOPLA_HTTP_OPEN_VOCAB_PLUGIN="$<TARGET_FILE:gopla_plugin_http_open_vocab>"
  GOPLA_GT_INSTANCES_PLUGIN="$<TARGET_FILE:gopla_plugin_gt_instances>"
  GOPLA_RULE_BASED_PLUGIN="$<TARGET_FILE:gopla_plugin_rule_based>"
  GOPLA_REFERENCE_PLUGIN="$<TARGET_FILE:gopla_plugin_reference>")
add_dependencies(gopla-test-placement-llm gopla_plugin_openai gopla_plugin_http_open_vocab gopla_plugin_gt_instances
  gopla_plugin_rule_based gopla_plugin_reference)
# Labels as a directory property: gtest_discover_tests splits a list given in PROPERTIES.
set_property(DIRECTORY APPEND PROPERTY LABELS placement llm)
gtest_discover_tests(gopla-test-placement-llm TEST_PREFIX "placement.llm." DISCOVERY_MODE PRE_TEST
  PROPERTIES TIMEOUT 60)
