gopla_add_plugin(assets SOURCES plugin.cpp LIBS gopla::datagen)
