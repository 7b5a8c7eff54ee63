gopla_add_plugin(assets SOURCES assets.cpp LIBS gopla::datagen)
