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
  add_subdirectory(placement)  # the placement domain the stages share
  add_subdirectory(evaluation)  # the benchmark: splits, metrics, runner, report
  # nn: the learned stages (libtorch, found at the top level), optional.
  if(GOPLA_HAVE_TORCH)
    add_subdirectory(nn)
  endif()
endif()
