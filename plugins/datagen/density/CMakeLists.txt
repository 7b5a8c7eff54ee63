gopla_add_plugin(density SOURCES plugin.cpp LIBS gopla::datagen)
