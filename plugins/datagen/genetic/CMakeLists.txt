gopla_add_plugin(genetic SOURCES genetic.cpp LIBS gopla::datagen)
