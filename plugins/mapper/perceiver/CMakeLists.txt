# Mapper `perceiver`: the learned affordance model of core/nn. Built only with
# libtorch (target gopla_nn); without it the tree builds and this plugin is absent.
if(NOT TARGET gopla_nn)
  return()
endif()
gopla_add_plugin(perceiver SOURCES plugin.cpp LIBS gopla::nn gopla::placement)
