gopla_add_plugin(refine_collisions SOURCES plugin.cpp LIBS gopla::datagen)
