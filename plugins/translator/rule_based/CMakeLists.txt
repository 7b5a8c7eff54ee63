# The rule-based English translator (plugin `rule_based`, library rule_based.so).
# Its pieces are a static library too, so that the unit tests reach them.
add_library(gopla_rule_based_core STATIC
  text.cpp phrases.cpp lexicon.cpp reference.cpp parser.cpp resolve.cpp free_side.cpp handedness.cpp
  plan_builder.cpp object_info.cpp rule_based_translator.cpp)
set_target_properties(gopla_rule_based_core PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(gopla_rule_based_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gopla_rule_based_core PUBLIC gopla::stages gopla::geometry gopla::placement)

gopla_add_plugin(rule_based SOURCES plugin.cpp LIBS gopla_rule_based_core)
