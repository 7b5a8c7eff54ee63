# The placement plugins (plugins/<kind>/<name>), each tested alone through the
# kernel's single-stage runner, and the whole offline pipeline end to end.
# One folder per area; real-data tests read GOPLA_SHARED_DATA (see geometry/).
set(GOPLA_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "the shared reference data")
file(GLOB GOPLA_PLACEMENT_TEST_DIRS CONFIGURE_DEPENDS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${GOPLA_PLACEMENT_TEST_DIRS})
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
