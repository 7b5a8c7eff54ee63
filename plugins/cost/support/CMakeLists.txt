gopla_add_plugin(support SOURCES plugin.cpp LIBS gopla::placement)
