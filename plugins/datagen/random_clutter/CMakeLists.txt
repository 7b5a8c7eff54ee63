gopla_add_plugin(random_clutter SOURCES random_clutter.cpp LIBS gopla::datagen)
