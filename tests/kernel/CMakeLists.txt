# Unit tests of the kernel: loader, YAML parsing and validation, extends and
# overrides, executor, cost sets, parameters, schema. ctest names: kernel.*
add_library(gopla_test_support STATIC support/support.cpp)
target_include_directories(gopla_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gopla_test_support PUBLIC gopla::kernel GTest::gtest)

# gopla_kernel_test(NAME SOURCES...): one GoogleTest executable, its tests
# registered with ctest as kernel.<Suite>.<Test>.
function(gopla_kernel_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE gopla_test_support gopla_test_fixture
    gopla_test_plugin_paths GTest::gtest_main ${CMAKE_DL_LIBS})
  add_dependencies(${name} ${GOPLA_TEST_PLUGIN_TARGETS})
  gtest_discover_tests(${name} TEST_PREFIX "kernel." DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS kernel TIMEOUT 120)
endfunction()

gopla_kernel_test(gopla-test-validation test_validation.cpp test_yaml_aliases.cpp test_nested.cpp)
gopla_kernel_test(gopla-test-extends test_extends.cpp test_overrides.cpp)
gopla_kernel_test(gopla-test-executor test_executor.cpp test_cost_set.cpp test_stage_runner.cpp test_sources.cpp)
gopla_kernel_test(gopla-test-params test_params.cpp test_param_binding.cpp)
gopla_kernel_test(gopla-test-schema test_schema.cpp)
gopla_kernel_test(gopla-test-loader test_loader.cpp test_lifetime.cpp)
gopla_kernel_test(gopla-test-registry test_registry.cpp test_payload.cpp test_install_paths.cpp)
