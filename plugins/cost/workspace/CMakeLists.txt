gopla_add_plugin(workspace SOURCES workspace_cost.cpp LIBS gopla::plugin_common)
