# The reference translator (plugin `reference`, library reference.so): plans
# copied from a reference scene's arrangement, with the data generator's
# scene-graph code.
gopla_add_plugin(reference SOURCES reference_translator.cpp reference_scene.cpp
  LIBS gopla::datagen gopla::geometry gopla::plugin_common nlohmann_json::nlohmann_json)
