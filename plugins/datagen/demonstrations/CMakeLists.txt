gopla_add_plugin(demonstrations SOURCES plugin.cpp LIBS gopla::datagen yaml-cpp)
