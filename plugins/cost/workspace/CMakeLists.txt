gopla_add_plugin(workspace SOURCES plugin.cpp LIBS gopla::placement)
