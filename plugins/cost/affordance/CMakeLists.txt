gopla_add_plugin(affordance SOURCES plugin.cpp LIBS gopla::placement nanoflann::nanoflann)
