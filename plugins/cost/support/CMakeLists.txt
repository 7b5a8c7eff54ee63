gopla_add_plugin(support SOURCES support_cost.cpp LIBS gopla::plugin_common)
