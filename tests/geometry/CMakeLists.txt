# One folder per area of the geometry layer, each with its own CMakeLists.txt.
# Real-data tests find ../shared/data through GOPLA_SHARED_DATA (skip with a
# message where it is absent).
set(GOPLA_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "the shared reference data")
foreach(area scene volume mesh categories)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
