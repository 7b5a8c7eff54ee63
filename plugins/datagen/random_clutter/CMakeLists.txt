gopla_add_plugin(random_clutter SOURCES plugin.cpp LIBS gopla::datagen)
