// The entry point of the example plugin library.
#include "gopla/kernel/plugin.hpp"

#include "example_plugins.hpp"

GOPLA_PLUGIN_LIBRARY(registrar) {
  using namespace gopla::plugins::examples;
  registrar.add<TabletopDetector>();
  registrar.add<KeywordTranslator>();
  registrar.add<GridFieldMapper>();
  registrar.add<GridSearchPlanner>();
  registrar.add<AffordanceCost>();
  registrar.add<FootprintOverlapCost>();
}
