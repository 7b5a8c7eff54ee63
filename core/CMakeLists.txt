# The kernel knows nothing about placement; types are the shared vocabulary;
# stages are the kind interfaces plugins implement; place is the embedding API
# (it inserts placed objects into scenes for `arrange`, so it needs geometry).
add_subdirectory(kernel)
add_subdirectory(types)
add_subdirectory(stages)
# datagen: the synthetic data generator (scene graphs, refinement, labels, data sets).
if(GOPLA_BUILD_GEOMETRY)
  add_subdirectory(geometry)
  add_subdirectory(datagen)
  add_subdirectory(place)
  add_subdirectory(evaluation)  # the benchmark: splits, metrics, runner, report
  # nn: the learned stages (libtorch), optional: everything else builds without it.
  if(NOT GOPLA_WITH_TORCH STREQUAL "OFF")
    find_package(Torch QUIET)
    if(Torch_FOUND)
      add_subdirectory(nn)
    elseif(GOPLA_WITH_TORCH STREQUAL "ON")
      message(FATAL_ERROR "GOPLA_WITH_TORCH=ON but libtorch was not found (Debian: libtorch-dev)")
    else()
      message(STATUS "gopla: libtorch not found, building without the learned stages")
    endif()
  endif()
endif()
