gopla_add_plugin(relation_field SOURCES relation_field.cpp LIBS gopla::plugin_common)
