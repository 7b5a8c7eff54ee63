# The kernel knows nothing about placement; types are the shared vocabulary;
# stages are the kind interfaces plugins implement; place is the embedding API.
add_subdirectory(kernel)
add_subdirectory(types)
add_subdirectory(stages)
add_subdirectory(place)
# datagen: the synthetic data generator's scene graphs, crossover, mutation.
if(GOPLA_BUILD_GEOMETRY)
  add_subdirectory(geometry)
  add_subdirectory(datagen)
endif()
