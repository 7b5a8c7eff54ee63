gopla_add_plugin(genetic SOURCES plugin.cpp LIBS gopla::datagen)
