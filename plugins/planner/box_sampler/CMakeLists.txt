gopla_add_plugin(box_sampler SOURCES box_sampler.cpp LIBS gopla::plugin_common)
