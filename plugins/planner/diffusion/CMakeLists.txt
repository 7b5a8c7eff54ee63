# Planner `diffusion`: the learned pose diffusion model of core/nn. Built only
# with libtorch (target gopla_nn); without it the tree builds and this plugin is absent.
if(NOT TARGET gopla_nn)
  return()
endif()
gopla_add_plugin(diffusion SOURCES diffusion_planner.cpp LIBS gopla::nn gopla::plugin_common)
# The checkpoint lookup shared with the mapper `perceiver` (learned_checkpoint.hpp),
# which also looks a relative checkpoint up in the source tree.
target_include_directories(gopla_plugin_diffusion PRIVATE ${PROJECT_SOURCE_DIR}/plugins/mapper/perceiver)
target_compile_definitions(gopla_plugin_diffusion PRIVATE GOPLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
