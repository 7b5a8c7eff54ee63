// Translator `rule_based`: the plugin library's entry point.
// The rule-based English translator: instruction + detections -> plans, with
// no model and no network. See docs/plugins/translators.md for what it reads.
//
// A request with a reference arrangement (Request::reference, `gopla place
// --reference`) goes to the nested translator `reference` instead.
//
//   - id: translate
//     kind: translator
//     plugin: rule_based
//     params: { synonym_threshold: 0.55, default_relation_for_near: right }
//     reference: { plugin: reference, params: { max_plans: 3 } }   # the default; none: refuse such requests
#include "gopla/kernel/plugin.hpp"

#include "rule_based_translator.hpp"

GOPLA_PLUGIN_LIBRARY(registrar) {
  registrar.add<gopla::plugins::rule_based::RuleBasedTranslator>();
}
