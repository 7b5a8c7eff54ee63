gopla_add_plugin(sampling SOURCES sampling_planner.cpp LIBS gopla::plugin_common)
