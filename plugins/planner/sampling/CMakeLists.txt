gopla_add_plugin(sampling SOURCES plugin.cpp LIBS gopla::placement)
