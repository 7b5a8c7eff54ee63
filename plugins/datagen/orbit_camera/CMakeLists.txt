gopla_add_plugin(orbit_camera SOURCES orbit_camera.cpp LIBS gopla::datagen)
