gopla_add_plugin(density SOURCES density.cpp LIBS gopla::datagen)
