# Test layout:
#   plugins/  real plugin libraries for the tests, good ones and broken ones
#   kernel/   unit tests of the kernel (loader, YAML, validation, executor)
#   fuzz/     libFuzzer target for the YAML loader + validator (GOPLA_FUZZ)
#   geometry/ the geometry layer: analytic answers and the real data in ../shared/data
#   cli/      tests of the gopla command, pipelines/, schemas/
#   datagen/  the data generator: demonstration scenes, scene graphs, crossover, mutation
#   placement/ the placement plugins alone (single-stage runner) and the offline pipeline end to end
#   evaluation/ the benchmark: metrics, ground truth, rates, `gopla bench` on a few cases
#   nn/       the learned stages' library: blocks, models, checkpoints, training (with libtorch)
#   install/  cmake --install, then the documented out-of-tree plugin and embedding examples
#   python/   the Python package `gopla` through pytest
#   bench/    Google Benchmark programs (built, not run, by ctest)
if(GOPLA_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # Test code is built at -O1: it mostly calls the libraries under test (which
  # keep the build's optimisation), and -O1 compiles gtest-heavy files 10-35 %
  # faster than -O3 (measured on three test files) on CI's 2 cores. The
  # benchmarks below measure, so they keep the build's own flags.
  get_directory_property(GOPLA_TESTS_BASE_OPTIONS COMPILE_OPTIONS)
  if(NOT CMAKE_BUILD_TYPE STREQUAL "Debug")
    add_compile_options(-O1)
  endif()
  add_subdirectory(plugins)
  add_subdirectory(kernel)
  if(GOPLA_BUILD_GEOMETRY)
    add_subdirectory(geometry)
    add_subdirectory(datagen)
  endif()
  if(GOPLA_BUILD_APPS)
    add_subdirectory(cli)
    add_subdirectory(install)
    add_subdirectory(placement)
    add_subdirectory(evaluation)
    add_subdirectory(nn)  # only with libtorch (it returns early without)
    add_subdirectory(python)  # only with pybind11 (it returns early without)
  endif()
  if(GOPLA_BUILD_BENCHMARKS)
    set_directory_properties(PROPERTIES COMPILE_OPTIONS "${GOPLA_TESTS_BASE_OPTIONS}")
    add_subdirectory(bench)
  endif()
endif()
if(GOPLA_FUZZ)
  add_subdirectory(fuzz)
endif()
