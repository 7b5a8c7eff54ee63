# Install tests (label "install"): cmake --install this build tree into a fresh
# prefix, then build the documented examples against it as a third party would
# and run them:
#   docs/examples/out_of_tree_plugin  find_package(gopla) + gopla_add_plugin, found
#                                     through GOPLA_PLUGIN_PATH by the installed `gopla`
#   docs/examples/embed               a program linking the kernel
#   docs/examples/place               a program placing a mug through gopla::Placer
# and the install on its own (install.relocated): copied elsewhere, run with
# the checkout and the build tree hidden, the command and `import gopla`.
# They need the complete build (the install copies what is built), so run them
# after `cmake --build`:  ctest --test-dir BUILD -L install --output-on-failure
set(work ${CMAKE_CURRENT_BINARY_DIR})
set(prefix ${work}/prefix)
set(script ${CMAKE_CURRENT_SOURCE_DIR}/install_step.cmake)
set(examples ${PROJECT_SOURCE_DIR}/docs/examples)
set(plugin_build ${work}/out_of_tree_plugin)
set(embed_build ${work}/embed)

# The examples must be compiled like the installed libraries.
set(example_flags ${CMAKE_CXX_FLAGS})
if(GOPLA_SANITIZE)
  string(APPEND example_flags " -fsanitize=address,undefined -fno-omit-frame-pointer")
endif()
# Single-config generators: the build type of this tree, whatever `ctest -C` says
# (`cmake --install --config X` would skip the files exported for the real one).
get_property(multi_config GLOBAL PROPERTY GENERATOR_IS_MULTI_CONFIG)
if(multi_config)
  set(config $<CONFIG>)
else()
  set(config ${CMAKE_BUILD_TYPE})
endif()
set(build_args -DGENERATOR=${CMAKE_GENERATOR} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
               -DBUILD_TYPE=${config} "-DCXX_FLAGS=${example_flags}")

# install_test(NAME STEP [-DVAR=VALUE...]): cmake -DSTEP=STEP -D... -P install_step.cmake
function(install_test name step)
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -DSTEP=${step} -DPREFIX=${prefix} ${ARGN} -P ${script})
endfunction()

set(install_config)
if(multi_config)
  set(install_config -DCONFIG=$<CONFIG>)
endif()
install_test(install.prefix install -DBUILD_TREE=${CMAKE_BINARY_DIR} ${install_config})
set_tests_properties(install.prefix PROPERTIES FIXTURES_SETUP gopla_install_prefix)

# Out-of-tree plugin.
install_test(install.plugin.build build
  -DSOURCE=${examples}/out_of_tree_plugin -DBINARY=${plugin_build} ${build_args})
set_tests_properties(install.plugin.build PROPERTIES
  FIXTURES_REQUIRED gopla_install_prefix FIXTURES_SETUP gopla_install_plugin)

set(plugin_args -DPLUGIN_DIR=${plugin_build}/plugins -DPIPELINE=${examples}/out_of_tree_plugin/pipeline.yaml
                -DWORK_DIR=${work})
install_test(install.plugin.listed plugins ${plugin_args})
install_test(install.plugin.validate validate ${plugin_args})
install_test(install.plugin.invalid invalid ${plugin_args})
install_test(install.plugin.run run ${plugin_args} -DREQUEST=${examples}/out_of_tree_plugin/request.yaml)
set_tests_properties(install.plugin.listed install.plugin.validate install.plugin.invalid install.plugin.run
  PROPERTIES FIXTURES_REQUIRED "gopla_install_prefix;gopla_install_plugin")

# Embedding program.
install_test(install.embed.build build -DSOURCE=${examples}/embed -DBINARY=${embed_build} ${build_args})
set_tests_properties(install.embed.build PROPERTIES
  FIXTURES_REQUIRED gopla_install_prefix FIXTURES_SETUP gopla_install_embed)

set(embed_args -DPROGRAM=${embed_build}/embed_example -DSCENE=${PROJECT_SOURCE_DIR}/data/demo/desk.yaml
               -DWORK_DIR=${work})
install_test(install.embed.run embed ${embed_args})
install_test(install.embed.invalid embed_invalid ${embed_args})
set_tests_properties(install.embed.run install.embed.invalid
  PROPERTIES FIXTURES_REQUIRED "gopla_install_prefix;gopla_install_embed")

# The same program built with pkg-config's flags only (no CMake package).
install_test(install.pkgconfig pkgconfig -DPC_DIR=${prefix}/${CMAKE_INSTALL_LIBDIR}/pkgconfig
  -DSOURCE=${examples}/embed/main.cpp -DBINARY=${work}/embed_pkgconfig -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
  -DSCENE=${PROJECT_SOURCE_DIR}/data/demo/desk.yaml)
set_tests_properties(install.pkgconfig PROPERTIES FIXTURES_REQUIRED gopla_install_prefix)

# Placement API program.
set(place_build ${work}/place)
install_test(install.place.build build -DSOURCE=${examples}/place -DBINARY=${place_build} ${build_args})
set_tests_properties(install.place.build PROPERTIES
  FIXTURES_REQUIRED gopla_install_prefix FIXTURES_SETUP gopla_install_place)
install_test(install.place.run place -DPROGRAM=${place_build}/place_example
  -DLAYOUT=${PROJECT_SOURCE_DIR}/data/demo/desk.yaml -DPIPELINE=${PROJECT_SOURCE_DIR}/pipelines/gopla-offline.yaml
  -DWORK_DIR=${work})
set_tests_properties(install.place.run PROPERTIES FIXTURES_REQUIRED "gopla_install_prefix;gopla_install_place")

# The install alone: moved elsewhere, source and build trees hidden (tests/install/relocated.sh).
if(TARGET gopla_python)
  add_test(NAME install.relocated COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/relocated.sh ${prefix}
    ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${GOPLA_PYTHON_EXECUTABLE})
  set_tests_properties(install.relocated PROPERTIES FIXTURES_REQUIRED gopla_install_prefix)
  set(relocated_test install.relocated)
endif()

set(install_tests ${relocated_test} install.place.build install.place.run install.prefix install.plugin.build install.plugin.listed install.plugin.validate
  install.plugin.invalid install.plugin.run install.embed.build install.embed.run install.embed.invalid
  install.pkgconfig)
set_tests_properties(${install_tests} PROPERTIES LABELS install TIMEOUT 300)
