# Install tests (label "install"): cmake --install this build tree into a fresh
# prefix, then build the documented examples against it as a third party would
# and run them:
#   docs/examples/out_of_tree_plugin  find_package(gopla) + gopla_add_plugin, found
#                                     through GOPLA_PLUGIN_PATH by the installed `gopla`
#   docs/examples/embed               a program linking the kernel
# They need the complete build (the install copies what is built), so run them
# after `cmake --build`:  ctest --test-dir BUILD -L install --output-on-failure
set(work ${CMAKE_CURRENT_BINARY_DIR})
set(prefix ${work}/prefix)
set(step ${CMAKE_COMMAND} -DPREFIX=${prefix} -P ${CMAKE_CURRENT_SOURCE_DIR}/install_step.cmake)
set(examples ${PROJECT_SOURCE_DIR}/docs/examples)
set(plugin_build ${work}/out_of_tree_plugin)
set(embed_build ${work}/embed)

# The examples must be compiled like the installed libraries.
set(example_flags ${CMAKE_CXX_FLAGS})
if(GOPLA_SANITIZE)
  string(APPEND example_flags " -fsanitize=address,undefined -fno-omit-frame-pointer")
endif()
set(build_args -DGENERATOR=${CMAKE_GENERATOR} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
               -DBUILD_TYPE=$<CONFIG> "-DCXX_FLAGS=${example_flags}")

add_test(NAME install.prefix
  COMMAND ${step} -DSTEP=install -DBUILD_TREE=${CMAKE_BINARY_DIR} -DCONFIG=$<CONFIG>)
set_tests_properties(install.prefix PROPERTIES FIXTURES_SETUP gopla_install_prefix)

# Out-of-tree plugin.
add_test(NAME install.plugin.build
  COMMAND ${step} -DSTEP=build -DSOURCE=${examples}/out_of_tree_plugin -DBINARY=${plugin_build} ${build_args})
set_tests_properties(install.plugin.build PROPERTIES
  FIXTURES_REQUIRED gopla_install_prefix FIXTURES_SETUP gopla_install_plugin)

set(plugin_args -DPLUGIN_DIR=${plugin_build}/plugins -DPIPELINE=${examples}/out_of_tree_plugin/pipeline.yaml
                -DWORK_DIR=${work})
add_test(NAME install.plugin.listed COMMAND ${step} -DSTEP=plugins ${plugin_args})
add_test(NAME install.plugin.validate COMMAND ${step} -DSTEP=validate ${plugin_args})
add_test(NAME install.plugin.invalid COMMAND ${step} -DSTEP=invalid ${plugin_args})
add_test(NAME install.plugin.run
  COMMAND ${step} -DSTEP=run ${plugin_args} -DREQUEST=${examples}/out_of_tree_plugin/request.yaml)
set_tests_properties(install.plugin.listed install.plugin.validate install.plugin.invalid install.plugin.run
  PROPERTIES FIXTURES_REQUIRED "gopla_install_prefix;gopla_install_plugin")

# Embedding program.
add_test(NAME install.embed.build
  COMMAND ${step} -DSTEP=build -DSOURCE=${examples}/embed -DBINARY=${embed_build} ${build_args})
set_tests_properties(install.embed.build PROPERTIES
  FIXTURES_REQUIRED gopla_install_prefix FIXTURES_SETUP gopla_install_embed)

set(embed_args -DPROGRAM=${embed_build}/embed_example -DSCENE=${PROJECT_SOURCE_DIR}/data/demo/desk.yaml
               -DWORK_DIR=${work})
add_test(NAME install.embed.run COMMAND ${step} -DSTEP=embed ${embed_args})
add_test(NAME install.embed.invalid COMMAND ${step} -DSTEP=embed_invalid ${embed_args})
set_tests_properties(install.embed.run install.embed.invalid
  PROPERTIES FIXTURES_REQUIRED "gopla_install_prefix;gopla_install_embed")

set(install_tests install.prefix install.plugin.build install.plugin.listed install.plugin.validate
  install.plugin.invalid install.plugin.run install.embed.build install.embed.run install.embed.invalid)
set_tests_properties(${install_tests} PROPERTIES LABELS install TIMEOUT 300)
