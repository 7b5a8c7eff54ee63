gopla_add_plugin(demonstrations SOURCES demonstrations.cpp LIBS gopla::datagen yaml-cpp)
