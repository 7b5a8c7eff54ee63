# Runs a fuzz target for a bounded time from the seeds in SEEDS and, with
# SEED_GLOB, the project's files matching it (found now, so that new ones
# count without reconfiguring). Any crash, leak, timeout or uncaught
# exception fails this script.
#
# cmake -DFUZZER=exe -DSOURCE_DIR=repo -DSEEDS=dir -DWORK_DIR=dir -DMAX_TOTAL_TIME=seconds
#       [-DDICT=file] [-DSEED_GLOB=pattern] [-DLEAK_SUPPRESSIONS=file] [-DEXPECT_CRASH=ON]
#       -P run_fuzz.cmake
foreach(var FUZZER SOURCE_DIR SEEDS WORK_DIR MAX_TOTAL_TIME)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_fuzz.cmake: ${var} is not set")
  endif()
endforeach()

file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR}/corpus ${WORK_DIR}/project ${WORK_DIR}/artifacts ${WORK_DIR}/cwd)

set(count 0)
if(DEFINED SEED_GLOB)
  file(GLOB_RECURSE project_seeds ${SOURCE_DIR}/${SEED_GLOB})
  foreach(file IN LISTS project_seeds)
    file(RELATIVE_PATH name ${SOURCE_DIR} ${file})
    string(REPLACE "/" "_" name ${name})
    configure_file(${file} ${WORK_DIR}/project/${name} COPYONLY)
  endforeach()
  list(LENGTH project_seeds count)
endif()
message(STATUS "fuzz seeds: ${count} project files, and ${SEEDS}")

if(DEFINED LEAK_SUPPRESSIONS)
  set(ENV{LSAN_OPTIONS} "suppressions=${LEAK_SUPPRESSIONS}")  # leaks of a library we cannot fix
endif()
set(dict_option)
if(DEFINED DICT)
  set(dict_option -dict=${DICT})
endif()
# The first folder receives new inputs; the seed folders are only read.
execute_process(
  COMMAND ${FUZZER} -max_total_time=${MAX_TOTAL_TIME} -timeout=10 -rss_limit_mb=2048 -max_len=4096
          ${dict_option} -artifact_prefix=${WORK_DIR}/artifacts/ -print_final_stats=1
          ${WORK_DIR}/corpus ${WORK_DIR}/project ${SEEDS}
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
