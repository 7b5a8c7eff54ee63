# Planner `diffusion`: the learned pose diffusion model of core/nn. Built only
# with libtorch (target gopla_nn); without it the tree builds and this plugin is absent.
if(NOT TARGET gopla_nn)
  return()
endif()
gopla_add_plugin(diffusion SOURCES plugin.cpp LIBS gopla::nn gopla::placement)
