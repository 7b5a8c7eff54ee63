gopla_add_plugin(orbit_camera SOURCES plugin.cpp LIBS gopla::datagen)
