gopla_add_plugin(box_sampler SOURCES plugin.cpp LIBS gopla::placement)
