# gopla_add_library(NAME SOURCES src...)
#
# One of gopla's own shared libraries, in the tree only (not installed with
# the package's CMake helpers): target gopla_NAME with alias gopla::NAME,
# exported as gopla::NAME, versioned like the project, its include/ folder
# public (and installed beside the library). Dependencies stay with the
# caller: target_link_libraries(gopla_NAME PUBLIC ... PRIVATE ...).
function(gopla_add_library NAME)
  cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "gopla_add_library(${NAME}): SOURCES is required")
  endif()
  set(target gopla_${NAME})
  add_library(${target} SHARED ${ARG_SOURCES})
  add_library(gopla::${NAME} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${NAME}
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  install(TARGETS ${target} EXPORT goplaTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
