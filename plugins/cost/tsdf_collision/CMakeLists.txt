gopla_add_plugin(tsdf_collision SOURCES tsdf_collision_cost.cpp LIBS gopla::plugin_common)
