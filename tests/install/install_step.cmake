# One step of the install tests, run as `cmake -DSTEP=... -D... -P install_step.cmake`.
#
#   STEP=install   BUILD_TREE PREFIX [CONFIG]     cmake --install BUILD_TREE into a fresh PREFIX
#   STEP=build     SOURCE BINARY PREFIX GENERATOR CXX_COMPILER [BUILD_TYPE CXX_FLAGS]
#                                                 configure + build a project against PREFIX
#   STEP=plugins   PREFIX PLUGIN_DIR              gopla plugins --json lists the new plugins
#   STEP=validate  PREFIX PLUGIN_DIR PIPELINE     gopla validate accepts the pipeline
#   STEP=invalid   PREFIX PLUGIN_DIR PIPELINE WORK_DIR
#                                                 gopla validate rejects a broken variant (exit 2)
#   STEP=run       PREFIX PLUGIN_DIR PIPELINE REQUEST WORK_DIR
#                                                 gopla run exits 0 and uses the new plugins
#   STEP=embed     PROGRAM SCENE                  the embedding example places the mug
#   STEP=embed_invalid PROGRAM SCENE WORK_DIR     ... and reports every diagnostic (exit 2)
#   STEP=place     PREFIX PROGRAM LAYOUT PIPELINE WORK_DIR
#                                                 the installed gopla renders the layout; the place
#                                                 example places a mug on it (exit 0, prints T_CO)
#   STEP=pkgconfig PC_DIR SOURCE BINARY SCENE CXX_COMPILER
#                                                 the embedding example built with pkg-config's
#                                                 flags alone places the mug
cmake_minimum_required(VERSION 3.20)

function(fail)
  string(JOIN "" text ${ARGN})
  message(FATAL_ERROR "install test '${STEP}': ${text}")
endfunction()

# Runs a command; fails unless it exits with `expected`. Output in <prefix>_out / _err.
function(run_checked prefix expected)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(JOIN " " shown ${ARGN})
  if(NOT "${rc}" STREQUAL "${expected}")
    fail("`${shown}` exited with ${rc}, expected ${expected}\n--- stdout\n${out}\n--- stderr\n${err}")
  endif()
  set(${prefix}_out "${out}" PARENT_SCOPE)
  set(${prefix}_err "${err}" PARENT_SCOPE)
endfunction()

function(json_get out json)
  string(JSON value ERROR_VARIABLE error GET "${json}" ${ARGN})
  if(error)
    string(JOIN "." where ${ARGN})
    fail("JSON has no ${where}: ${error}")
  endif()
  set(${out} "${value}" PARENT_SCOPE)
endfunction()

# The plugin entry of `gopla plugins --json` with this kind and name.
function(find_plugin out json kind name)
  string(JSON count LENGTH "${json}")
  if(count GREATER 0)
    math(EXPR last "${count} - 1")
    foreach(i RANGE ${last})
      string(JSON k GET "${json}" ${i} kind)
      string(JSON n GET "${json}" ${i} name)
      if(k STREQUAL kind AND n STREQUAL name)
        string(JSON entry GET "${json}" ${i})
        set(${out} "${entry}" PARENT_SCOPE)
        return()
      endif()
    endforeach()
  endif()
  fail("`gopla plugins --json` does not list the ${kind} plugin '${name}':\n${json}")
endfunction()

# The out-of-tree plugins come from PLUGIN_DIR only; the bundled ones from the
# installed gopla's own plugin folder.
if(DEFINED PLUGIN_DIR)
  set(ENV{GOPLA_PLUGIN_PATH} "${PLUGIN_DIR}")
else()
  unset(ENV{GOPLA_PLUGIN_PATH})
endif()
set(gopla "${PREFIX}/bin/gopla")

if(STEP STREQUAL "install")
  file(REMOVE_RECURSE "${PREFIX}")
  set(config_args)
  if(CONFIG)
    set(config_args --config "${CONFIG}")
  endif()
  run_checked(install 0 "${CMAKE_COMMAND}" --install "${BUILD_TREE}" --prefix "${PREFIX}" ${config_args})
  foreach(file bin/gopla)
    if(NOT EXISTS "${PREFIX}/${file}")
      fail("${PREFIX}/${file} was not installed")
    endif()
  endforeach()
  file(GLOB_RECURSE configs "${PREFIX}/*/goplaConfig.cmake")
  file(GLOB_RECURSE bundled "${PREFIX}/*/gopla/plugins/examples.so")
  if(NOT configs OR NOT bundled)
    fail("the install lacks goplaConfig.cmake or the bundled examples.so")
  endif()

elseif(STEP STREQUAL "build")
  file(REMOVE_RECURSE "${BINARY}")
  if(NOT BUILD_TYPE)
    set(BUILD_TYPE Release)
  endif()
  run_checked(configure 0 "${CMAKE_COMMAND}" -S "${SOURCE}" -B "${BINARY}" -G "${GENERATOR}"
    "-DCMAKE_PREFIX_PATH=${PREFIX}" "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}"
    "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}" "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}")
  # It must have found the gopla just installed, not another one on the machine.
  file(STRINGS "${BINARY}/CMakeCache.txt" found REGEX "^gopla_DIR:")
  string(REGEX REPLACE "^gopla_DIR:[A-Z]+=" "" found "${found}")
  file(REAL_PATH "${PREFIX}" real_prefix)
  file(REAL_PATH "${found}" real_found)
  string(FIND "${real_found}" "${real_prefix}/" at)
  if(NOT at EQUAL 0)
    fail("find_package(gopla) found '${found}', not the package under ${PREFIX}")
  endif()
  run_checked(build 0 "${CMAKE_COMMAND}" --build "${BINARY}" --config "${BUILD_TYPE}")

elseif(STEP STREQUAL "plugins")
  run_checked(list 0 "${gopla}" plugins --json)
  string(JSON kind ERROR_VARIABLE error TYPE "${list_out}")
  if(error OR NOT kind STREQUAL "ARRAY")
    fail("stdout of `gopla plugins --json` is not a JSON array:\n${list_out}\n--- stderr\n${list_err}")
  endif()
  file(REAL_PATH "${PLUGIN_DIR}/handedness.so" library)
  foreach(entry_spec "translator;handedness" "cost;edge_clearance")
    list(GET entry_spec 0 kind)
    list(GET entry_spec 1 name)
    find_plugin(entry "${list_out}" ${kind} ${name})
    foreach(field name kind version library params)
      json_get(value "${entry}" ${field})
    endforeach()
    json_get(version "${entry}" version)
    json_get(from "${entry}" library)
    if(NOT version STREQUAL "1.0.0")
      fail("${name}: version '${version}', expected 1.0.0")
    endif()
    file(REAL_PATH "${from}" from)
    if(NOT from STREQUAL library)
      fail("${name}: library '${from}', expected ${library}")
    endif()
  endforeach()
  # Parameters as declared: the translator's `anchor` is required, `hand` an enum with a default.
  find_plugin(entry "${list_out}" translator handedness)
  json_get(first "${entry}" params 0 name)
  json_get(required "${entry}" params 0 required)
  json_get(hand_type "${entry}" params 1 type)
  json_get(hand_default "${entry}" params 1 default)
  if(NOT first STREQUAL "anchor" OR NOT required OR NOT hand_type STREQUAL "enum" OR NOT hand_default STREQUAL "auto")
    fail("handedness parameters are not as declared:\n${entry}")
  endif()
  # The bundled plugins still come from the installed folder.
  find_plugin(entry "${list_out}" detector tabletop_yaml)

elseif(STEP STREQUAL "validate")
  run_checked(validate 0 "${gopla}" validate "${PIPELINE}" --graph)
  foreach(expected "pipeline.yaml: ok" "translate: translator handedness" "cost edge_clearance(edge_clearance) x 200.0")
    string(FIND "${validate_out}" "${expected}" at)
    if(at LESS 0)
      fail("`gopla validate --graph` does not print '${expected}':\n${validate_out}")
    endif()
  endforeach()

elseif(STEP STREQUAL "invalid")
  # The same pipeline without the required parameter and with a margin out of range.
  file(READ "${PIPELINE}" text)
  string(REPLACE "params: { anchor: keyboard, diagonal: false }" "params: { diagonal: false }" text "${text}")
  string(REPLACE "margin: 0.05" "margin: 2.0" text "${text}")
  set(broken "${WORK_DIR}/broken_pipeline.yaml")
  file(WRITE "${broken}" "${text}")
  run_checked(validate 2 "${gopla}" validate "${broken}")
  foreach(expected "error: stage 'translate': missing required parameter 'anchor'"
                   "error: stage 'plan' cost 'edge_clearance': parameter 'margin' = 2.0 is out of range"
                   "2 error(s)")
    string(FIND "${validate_err}" "${expected}" at)
    if(at LESS 0)
      fail("`gopla validate` on a broken pipeline does not report '${expected}':\n${validate_err}")
    endif()
  endforeach()
  if(NOT validate_err MATCHES "broken_pipeline.yaml:[0-9]+:[0-9]+: error: ")
    fail("diagnostics are not FILE:LINE:COL: error: MESSAGE:\n${validate_err}")
  endif()

elseif(STEP STREQUAL "run")
  set(result "${WORK_DIR}/result.json")
  file(REMOVE "${result}")
  run_checked(run 0 "${gopla}" run "${PIPELINE}" --request "${REQUEST}" --out "${result}")
  file(READ "${result}" json)
  json_get(translator "${json}" outputs translate.plans value translator)
  json_get(relation "${json}" outputs translate.plans value plans 0 relation)
  json_get(feasible "${json}" outputs plan.placement value feasible)
  json_get(x "${json}" outputs plan.placement value pose x)
  if(NOT translator STREQUAL "handedness" OR NOT relation STREQUAL "left" OR NOT feasible)
    fail("unexpected result: translator '${translator}', relation '${relation}', feasible ${feasible}")
  endif()
  if(NOT x MATCHES "^-")
    fail("a left-hander's pen should go left of the keyboard (x < 0), got x = ${x}")
  endif()
  string(JSON terms LENGTH "${json}" outputs plan.placement value cost_terms)
  set(found FALSE)
  math(EXPR last "${terms} - 1")
  foreach(i RANGE ${last})
    json_get(id "${json}" outputs plan.placement value cost_terms ${i} id)
    json_get(evaluations "${json}" outputs plan.placement value cost_terms ${i} evaluations)
    if(id STREQUAL "edge_clearance" AND evaluations GREATER 0)
      set(found TRUE)
    endif()
  endforeach()
  if(NOT found)
    fail("the result has no evaluated cost term edge_clearance")
  endif()

elseif(STEP STREQUAL "place")
  set(scene "${WORK_DIR}/place-scene")
  run_checked(render 0 "${PREFIX}/bin/gopla" scene render "${LAYOUT}" --out "${scene}")
  run_checked(place 0 "${PROGRAM}" "${PIPELINE}" "${scene}" mug "put the mug to the right of the keyboard")
  foreach(expected "placed: x=" "T_CO =" "plan: right of 2 keyboard")
    string(FIND "${place_out}" "${expected}" at)
    if(at LESS 0)
      fail("place_example does not print '${expected}':\n${place_out}\n--- stderr\n${place_err}")
    endif()
  endforeach()
elseif(STEP STREQUAL "embed")
  run_checked(embed 0 "${PROGRAM}" "${SCENE}")
  foreach(expected "pipeline embedded ran in" "placement: x=" "cost near_viewer: ")
    string(FIND "${embed_out}" "${expected}" at)
    if(at LESS 0)
      fail("embed_example does not print '${expected}':\n${embed_out}\n--- stderr\n${embed_err}")
    endif()
  endforeach()
  run_checked(embed_json 0 "${PROGRAM}" "${SCENE}" --json)
  json_get(pipeline "${embed_json_out}" pipeline)
  json_get(best_x "${embed_json_out}" outputs plan.placement value pose x)

elseif(STEP STREQUAL "pkgconfig")
  set(ENV{PKG_CONFIG_PATH} "${PC_DIR}")
  run_checked(flags 0 pkg-config --cflags --libs gopla)
  run_checked(libdir 0 pkg-config --variable=libdir gopla)
  run_checked(plugins 0 pkg-config --variable=plugindir gopla)
  string(STRIP "${flags_out}" flags)
  string(STRIP "${libdir_out}" libdir)
  string(STRIP "${plugins_out}" plugindir)
  separate_arguments(flag_list UNIX_COMMAND "${flags}")
  run_checked(compile 0 "${CXX_COMPILER}" -O1 "${SOURCE}" -o "${BINARY}" ${flag_list}
              "-DGOPLA_INSTALLED_PLUGIN_DIR=\"${plugindir}\"" "-Wl,-rpath,${libdir}")
  run_checked(embed 0 "${BINARY}" "${SCENE}")
  string(FIND "${embed_out}" "placement: x=" at)
  if(at LESS 0)
    fail("the pkg-config build does not place:\n${embed_out}\n--- stderr\n${embed_err}")
  endif()

elseif(STEP STREQUAL "embed_invalid")
  set(broken "${WORK_DIR}/embed_broken.yaml")
  file(WRITE "${broken}" "gopla: 1
stages:
  - { id: detect, kind: detector, plugin: tabletop_yml }
  - { id: translate, kind: translator, plugin: keyword }
  - { id: map, kind: mapper, plugin: grid_field }
  - id: plan
    kind: planner
    plugin: grid_search
    params: { hypotheses: 0 }
    costs: [ { plugin: near_viewer, weight: -1 } ]
")
  run_checked(embed 2 "${PROGRAM}" "${SCENE}" "${broken}" --set plan.keep=abc)
  # Every problem, each at its line (columns are the kernel tests' business).
  foreach(expected "embed_broken\\.yaml:3:[0-9]+: error: stage 'detect': unknown detector plugin 'tabletop_yml'"
                   "embed_broken\\.yaml:9:[0-9]+: error: stage 'plan': parameter 'hypotheses' = 0 is out of range"
                   "embed_broken\\.yaml:10:[0-9]+: error: stage 'plan' cost 'near_viewer': parameter 'weight'"
                   "--set:1:[0-9]+: error: stage 'plan': parameter 'keep' must be int")
    if(NOT embed_err MATCHES "${expected}")
      fail("embed_example does not report '${expected}':\n${embed_err}")
    endif()
  endforeach()

else()
  fail("unknown STEP")
endif()
