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
#   bench/    Google Benchmark programs (built, not run, by ctest)
if(GOPLA_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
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
  endif()
  if(GOPLA_BUILD_BENCHMARKS)
    add_subdirectory(bench)
  endif()
endif()
if(GOPLA_FUZZ)
  add_subdirectory(fuzz)
endif()
