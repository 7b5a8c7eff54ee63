# gopla_add_plugin(NAME SOURCES src... [LIBS lib...] [OUTPUT_DIR dir] [NO_INSTALL])
#
# Builds the plugin library NAME.so (target gopla_plugin_NAME) against the
# gopla kernel and stage interfaces. In the gopla tree it lands in
# build/lib/gopla/plugins; out of tree in ${CMAKE_BINARY_DIR}/plugins unless
# OUTPUT_DIR says otherwise: point GOPLA_PLUGIN_PATH at that folder.
function(gopla_add_plugin NAME)
  cmake_parse_arguments(ARG "NO_INSTALL" "OUTPUT_DIR" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "gopla_add_plugin(${NAME}): SOURCES is required")
  endif()
  set(target gopla_plugin_${NAME})
  add_library(${target} MODULE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE gopla::stages ${ARG_LIBS})
  if(ARG_OUTPUT_DIR)
    set(out ${ARG_OUTPUT_DIR})
  elseif(DEFINED GOPLA_PLUGIN_OUTPUT_DIRECTORY)
    set(out ${GOPLA_PLUGIN_OUTPUT_DIRECTORY})
  else()
    set(out ${CMAKE_BINARY_DIR}/plugins)
  endif()
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    OUTPUT_NAME ${NAME}
    LIBRARY_OUTPUT_DIRECTORY ${out}
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    INSTALL_RPATH "$ORIGIN/../..")
  # The gopla tree's own plugins: what `make demo` builds (gopla_app).
  if(DEFINED GOPLA_PLUGIN_OUTPUT_DIRECTORY AND NOT ARG_OUTPUT_DIR)
    set_property(GLOBAL APPEND PROPERTY GOPLA_PLUGIN_TARGETS ${target})
  endif()
  if(DEFINED GOPLA_INSTALL_PLUGIN_DIR AND NOT ARG_NO_INSTALL)
    install(TARGETS ${target} LIBRARY DESTINATION ${GOPLA_INSTALL_PLUGIN_DIR})
  endif()
endfunction()
