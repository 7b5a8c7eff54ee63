# The bundled plugins: one shared library each, in plugins/<kind>/<name>/
# (the data-generation stages in plugins/datagen/<name>/),
# and the HTTP client the model-server plugins share (plugins/http); the
# placement domain they share is core/placement.
# Found here so that every plugin folder below sees the imported targets.
find_package(NLopt REQUIRED)
find_package(nanoflann REQUIRED)
add_subdirectory(examples)
add_subdirectory(http)  # the HTTP client of the model-server plugins
file(GLOB GOPLA_PLUGIN_DIRS CONFIGURE_DEPENDS LIST_DIRECTORIES true
     ${CMAKE_CURRENT_SOURCE_DIR}/detector/* ${CMAKE_CURRENT_SOURCE_DIR}/translator/*
     ${CMAKE_CURRENT_SOURCE_DIR}/mapper/* ${CMAKE_CURRENT_SOURCE_DIR}/planner/*
     ${CMAKE_CURRENT_SOURCE_DIR}/cost/* ${CMAKE_CURRENT_SOURCE_DIR}/datagen/*)
foreach(dir ${GOPLA_PLUGIN_DIRS})
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
