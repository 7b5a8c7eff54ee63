gopla_add_plugin(affordance_sampler SOURCES affordance_sampler.cpp LIBS gopla::plugin_common)
