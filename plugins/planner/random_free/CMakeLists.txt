gopla_add_plugin(random_free SOURCES random_free.cpp LIBS gopla::plugin_common)
