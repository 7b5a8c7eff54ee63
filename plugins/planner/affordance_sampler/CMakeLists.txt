gopla_add_plugin(affordance_sampler SOURCES plugin.cpp LIBS gopla::placement)
