gopla_add_plugin(random_free SOURCES plugin.cpp LIBS gopla::placement)
