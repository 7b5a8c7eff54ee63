gopla_add_plugin(tsdf_collision SOURCES plugin.cpp LIBS gopla::placement)
