# Runs the pipeline fuzzer for a bounded time, seeded with the project's
# pipeline files (found now, so that new ones count without reconfiguring) and
# the seeds in SEEDS. Any crash, leak, timeout or exception fails this script.
#
# cmake -DFUZZER=exe -DSOURCE_DIR=repo -DSEEDS=dir -DDICT=file -DWORK_DIR=dir
#       -DMAX_TOTAL_TIME=seconds [-DEXPECT_CRASH=ON] -P run_fuzz.cmake
foreach(var FUZZER SOURCE_DIR SEEDS DICT WORK_DIR MAX_TOTAL_TIME)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_fuzz.cmake: ${var} is not set")
  endif()
endforeach()

file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR}/corpus ${WORK_DIR}/pipelines ${WORK_DIR}/artifacts ${WORK_DIR}/cwd)

file(GLOB_RECURSE pipelines ${SOURCE_DIR}/pipelines/*.yaml)
foreach(file IN LISTS pipelines)
  file(RELATIVE_PATH name ${SOURCE_DIR} ${file})
  string(REPLACE "/" "_" name ${name})
  configure_file(${file} ${WORK_DIR}/pipelines/${name} COPYONLY)
endforeach()
list(LENGTH pipelines count)
message(STATUS "fuzz seeds: ${count} files from pipelines/, and ${SEEDS}")

# The first folder receives new inputs; the seed folders are only read.
execute_process(
  COMMAND ${FUZZER} -max_total_time=${MAX_TOTAL_TIME} -timeout=10 -rss_limit_mb=2048 -max_len=4096
          -dict=${DICT} -artifact_prefix=${WORK_DIR}/artifacts/ -print_final_stats=1
          ${WORK_DIR}/corpus ${WORK_DIR}/pipelines ${SEEDS}
  WORKING_DIRECTORY ${WORK_DIR}/cwd
  RESULT_VARIABLE rc)
file(GLOB artifacts ${WORK_DIR}/artifacts/*)
if(EXPECT_CRASH)
  # Self-test of this script: the run must fail and leave a crash reproducer.
  file(GLOB crashes ${WORK_DIR}/artifacts/crash-*)
  if(rc EQUAL 0 OR NOT crashes)
    message(FATAL_ERROR "expected a crash, got exit ${rc} and artifacts '${artifacts}'")
  endif()
  message(STATUS "crash detected as expected (exit ${rc})")
elseif(NOT rc EQUAL 0)
  message(FATAL_ERROR "the fuzzer failed (exit ${rc}); reproducers: ${artifacts}")
endif()
