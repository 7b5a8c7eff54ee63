# The rule_based translator (plugins/translator/rule_based): its pieces linked
# directly (tokeniser, phrase table, references, free-side geometry), and the
# plugin library loaded by path and run alone through the single-stage runner
# on the instruction corpus (corpus.yaml); with the reference translator, a
# request's reference arrangement. ctest names: placement.translator.<Suite>.<Test>.
add_executable(gopla-test-placement-translator-units test_phrases.cpp test_reference.cpp test_geometry.cpp)
target_link_libraries(gopla-test-placement-translator-units PRIVATE gopla_rule_based_core GTest::gtest_main)

add_executable(gopla-test-placement-translator-corpus test_corpus.cpp)
target_link_libraries(gopla-test-placement-translator-corpus PRIVATE gopla::stages yaml-cpp GTest::gtest_main)
target_compile_definitions(gopla-test-placement-translator-corpus PRIVATE
  GOPLA_RULE_BASED_PLUGIN="$<TARGET_FILE:gopla_plugin_rule_based>"
  GOPLA_TRANSLATOR_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus.yaml")
add_dependencies(gopla-test-placement-translator-corpus gopla_plugin_rule_based)

add_executable(gopla-test-placement-translator-reference test_request_reference.cpp)
target_link_libraries(gopla-test-placement-translator-reference PRIVATE gopla::stages GTest::gtest_main)
target_compile_definitions(gopla-test-placement-translator-reference PRIVATE
  GOPLA_RULE_BASED_PLUGIN="$<TARGET_FILE:gopla_plugin_rule_based>"
  GOPLA_REFERENCE_PLUGIN="$<TARGET_FILE:gopla_plugin_reference>"
  GOPLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(gopla-test-placement-translator-reference gopla_plugin_rule_based gopla_plugin_reference)

# Labels as a directory property: gtest_discover_tests splits a list given in PROPERTIES.
set_property(DIRECTORY APPEND PROPERTY LABELS placement translator)
foreach(exe gopla-test-placement-translator-units gopla-test-placement-translator-corpus
    gopla-test-placement-translator-reference)
  gtest_discover_tests(${exe} TEST_PREFIX "placement.translator." DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 60)
endforeach()
