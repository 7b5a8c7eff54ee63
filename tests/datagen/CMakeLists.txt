# Tests of the data generator (paper §III-C, docs/datagen.md): one folder per
# area, each with its own CMakeLists.txt; every test here is labelled
# `datagen` (ctest -L datagen).
set_property(DIRECTORY APPEND PROPERTY LABELS datagen)
file(GLOB GOPLA_DATAGEN_AREAS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT GOPLA_DATAGEN_AREAS)
foreach(area ${GOPLA_DATAGEN_AREAS})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${area} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
