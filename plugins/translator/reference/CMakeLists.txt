# The reference translator (plugin `reference`, library reference.so): plans
# copied from a reference scene's arrangement, with the data generator's
# scene-graph code.
gopla_add_plugin(reference SOURCES plugin.cpp reference_scene.cpp
  LIBS gopla::datagen gopla::geometry gopla::placement nlohmann_json::nlohmann_json)
