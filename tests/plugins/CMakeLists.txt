# Real plugin libraries for the kernel tests: good ones and deliberately broken
# ones. Each lands in its own folder under tests/plugins/ of the build tree so
# that the built-in plugin folder (lib/gopla/plugins) holds only real plugins.
set(plugin_root ${CMAKE_BINARY_DIR}/tests/plugins)

# The fixture plugin classes, header-only: compiled into `good` here, and into
# the in-process tests and the fuzzer directly.
add_library(gopla_test_fixture INTERFACE)
target_include_directories(gopla_test_fixture INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/fixture)
target_link_libraries(gopla_test_fixture INTERFACE gopla::stages)

gopla_add_plugin(good SOURCES good/good_plugin.cpp LIBS gopla_test_fixture
  OUTPUT_DIR ${plugin_root}/good NO_INSTALL)
# `mixed/`: a good library next to a foreign one, for directory scans.
gopla_add_plugin(second SOURCES second/second_plugin.cpp OUTPUT_DIR ${plugin_root}/mixed NO_INSTALL)
gopla_add_plugin(missing_entry SOURCES missing_entry/missing_entry.cpp
  OUTPUT_DIR ${plugin_root}/missing_entry NO_INSTALL)
gopla_add_plugin(abi_mismatch SOURCES abi_mismatch/abi_mismatch.cpp
  OUTPUT_DIR ${plugin_root}/abi_mismatch NO_INSTALL)
gopla_add_plugin(abi_only SOURCES abi_only/abi_only.cpp OUTPUT_DIR ${plugin_root}/abi_only NO_INSTALL)
gopla_add_plugin(throwing_ctor SOURCES throwing_ctor/throwing_ctor.cpp
  OUTPUT_DIR ${plugin_root}/throwing_ctor NO_INSTALL)
gopla_add_plugin(entry_throws SOURCES entry_throws/entry_throws.cpp
  OUTPUT_DIR ${plugin_root}/entry_throws NO_INSTALL)

# Not a gopla plugin at all: no gopla_add_plugin, no gopla libraries.
add_library(gopla_test_foreign MODULE foreign/foreign.cpp)
set_target_properties(gopla_test_foreign PROPERTIES PREFIX "" OUTPUT_NAME foreign
  LIBRARY_OUTPUT_DIRECTORY ${plugin_root}/mixed)

set(test_plugin_targets
  gopla_plugin_good gopla_plugin_second gopla_plugin_missing_entry gopla_plugin_abi_mismatch
  gopla_plugin_abi_only gopla_plugin_throwing_ctor gopla_plugin_entry_throws gopla_test_foreign)

# Paths of the built libraries, for the tests: link gopla_test_plugin_paths
# and depend on GOPLA_TEST_PLUGIN_TARGETS.
add_library(gopla_test_plugin_paths INTERFACE)
target_compile_definitions(gopla_test_plugin_paths INTERFACE
  GOPLA_TEST_GOOD_PLUGIN="$<TARGET_FILE:gopla_plugin_good>"
  GOPLA_TEST_SECOND_PLUGIN="$<TARGET_FILE:gopla_plugin_second>"
  GOPLA_TEST_MISSING_ENTRY_PLUGIN="$<TARGET_FILE:gopla_plugin_missing_entry>"
  GOPLA_TEST_ABI_MISMATCH_PLUGIN="$<TARGET_FILE:gopla_plugin_abi_mismatch>"
  GOPLA_TEST_ABI_ONLY_PLUGIN="$<TARGET_FILE:gopla_plugin_abi_only>"
  GOPLA_TEST_THROWING_CTOR_PLUGIN="$<TARGET_FILE:gopla_plugin_throwing_ctor>"
  GOPLA_TEST_ENTRY_THROWS_PLUGIN="$<TARGET_FILE:gopla_plugin_entry_throws>"
  GOPLA_TEST_FOREIGN_LIBRARY="$<TARGET_FILE:gopla_test_foreign>"
  GOPLA_TEST_MIXED_DIR="$<TARGET_FILE_DIR:gopla_test_foreign>")
set(GOPLA_TEST_PLUGIN_TARGETS ${test_plugin_targets} PARENT_SCOPE)
