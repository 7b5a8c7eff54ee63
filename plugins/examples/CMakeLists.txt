gopla_add_plugin(examples
  SOURCES plugin.cpp tabletop.cpp tabletop_detector.cpp keyword_translator.cpp grid_mapper.cpp
          grid_planner.cpp costs.cpp
  LIBS yaml-cpp)
