gopla_add_plugin(affordance SOURCES affordance_cost.cpp LIBS gopla::plugin_common nanoflann::nanoflann)
