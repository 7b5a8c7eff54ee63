# The kernel knows nothing about placement; types are the shared vocabulary;
# stages are the kind interfaces plugins implement.
add_subdirectory(kernel)
add_subdirectory(types)
add_subdirectory(stages)
if(GOPLA_BUILD_GEOMETRY)
  add_subdirectory(geometry)
endif()
