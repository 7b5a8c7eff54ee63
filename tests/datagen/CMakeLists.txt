# Tests of the data generator (paper §III-C, docs/datagen.md): one folder per
# area, each with its own CMakeLists.txt; every test here is labelled
# `datagen` (ctest -L datagen).
set_property(DIRECTORY APPEND PROPERTY LABELS datagen)
file(GLOB GOPLA_DATAGEN_AREAS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT GOPLA_DATAGEN_AREAS)
foreach(area ${GOPLA_DATAGEN_AREAS})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${area} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

# The benchmark splits (pipelines/bench/syn-*.yaml) and their `density` augmenter:
# ctest names datagen.bench.Density and datagen.bench.Splits.
add_executable(gopla-test-datagen-bench test_bench_splits.cpp)
target_link_libraries(gopla-test-datagen-bench PRIVATE gopla::datagen nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(gopla-test-datagen-bench PRIVATE GOPLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GOPLA_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/gopla/plugins")
add_dependencies(gopla-test-datagen-bench gopla_plugin_density gopla_plugin_demonstrations gopla_plugin_genetic
  gopla_plugin_assets gopla_plugin_refine_collisions gopla_plugin_orbit_camera gopla_plugin_placement_labels)
# Two ctest entries, not one per test: the tests take milliseconds, starting the program 0.7 s.
add_test(NAME datagen.bench.Density COMMAND gopla-test-datagen-bench --gtest_filter=Density.*)
add_test(NAME datagen.bench.Splits COMMAND gopla-test-datagen-bench --gtest_filter=Splits/*)
set_tests_properties(datagen.bench.Density datagen.bench.Splits PROPERTIES TIMEOUT 120)
