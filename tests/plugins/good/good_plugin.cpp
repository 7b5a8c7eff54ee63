// The `good` test library: every fixture plugin, registered the ordinary way.
#include "gopla/kernel/plugin.hpp"
#include "gopla_test/fixture_plugins.hpp"

GOPLA_PLUGIN_LIBRARY(registrar) {
  gopla_test::GoodPlugins::add_to(registrar);
}
