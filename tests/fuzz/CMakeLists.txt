# libFuzzer target for the YAML loader and validator (GOPLA_FUZZ=ON, clang++):
# gopla-fuzz-pipeline, run bounded by the ctest test fuzz_pipeline_yaml.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "GOPLA_FUZZ needs clang++ (libFuzzer): tests/fuzz is skipped")
  return()
endif()

set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
add_executable(gopla-fuzz-pipeline fuzz_pipeline.cpp)
target_include_directories(gopla-fuzz-pipeline PRIVATE ${PROJECT_SOURCE_DIR}/tests/plugins/fixture)
target_link_libraries(gopla-fuzz-pipeline PRIVATE gopla::stages)
target_compile_options(gopla-fuzz-pipeline PRIVATE ${fuzz_flags})
target_link_options(gopla-fuzz-pipeline PRIVATE ${fuzz_flags})
# Coverage feedback from the parser and validator, not only from the harness.
# The sanitizer runtime, linked into every executable of a GOPLA_SANITIZE
# build, supplies the coverage callbacks to the other programs.
if(GOPLA_SANITIZE)
  target_compile_options(gopla_kernel PRIVATE -fsanitize=fuzzer-no-link)
endif()

set(GOPLA_FUZZ_SECONDS 60 CACHE STRING "How long the fuzz_pipeline_yaml test fuzzes")
function(gopla_fuzz_test name seeds seconds)
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:gopla-fuzz-pipeline> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DSEEDS=${seeds} -DDICT=${CMAKE_CURRENT_SOURCE_DIR}/pipeline.dict
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${name} -DMAX_TOTAL_TIME=${seconds} ${ARGN}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.cmake)
  set_tests_properties(${name} PROPERTIES LABELS fuzz TIMEOUT 600)
endfunction()

gopla_fuzz_test(fuzz_pipeline_yaml ${CMAKE_CURRENT_SOURCE_DIR}/corpus ${GOPLA_FUZZ_SECONDS})
# The harness traps on a marker input when GOPLA_FUZZ_SELF_TEST is set: the run
# must then fail with a reproducer, which shows that a crash does fail
# fuzz_pipeline_yaml.
gopla_fuzz_test(fuzz_pipeline_yaml_self_test ${CMAKE_CURRENT_SOURCE_DIR}/self_test 5 -DEXPECT_CRASH=ON)
set_tests_properties(fuzz_pipeline_yaml_self_test PROPERTIES ENVIRONMENT GOPLA_FUZZ_SELF_TEST=1)
