gopla_add_plugin(placement_labels SOURCES placement_labels.cpp LIBS gopla::datagen)
