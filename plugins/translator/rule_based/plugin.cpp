// The entry point of the rule_based plugin library.
#include "gopla/kernel/plugin.hpp"

#include "rule_based_translator.hpp"

GOPLA_PLUGIN_LIBRARY(registrar) {
  registrar.add<gopla::rule_based::RuleBasedTranslator>();
}
