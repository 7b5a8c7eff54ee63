gopla_add_plugin(relation_field SOURCES plugin.cpp LIBS gopla::placement)
