gopla_add_plugin(placement_labels SOURCES plugin.cpp LIBS gopla::datagen)
