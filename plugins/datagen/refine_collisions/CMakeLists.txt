gopla_add_plugin(refine_collisions SOURCES refine_collisions.cpp LIBS gopla::datagen)
