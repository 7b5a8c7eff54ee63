// The rule-based English translator: instruction + detections -> plans, with
// no model and no network. See docs/plugins/translators.md for what it reads.
// The plugin's YAML stanza is at the top of plugin.cpp.
#pragma once

#include <vector>

#include "gopla/geometry/categories.hpp"
#include "gopla/stages/translator.hpp"
#include "resolve.hpp"

namespace gopla::plugins::rule_based {

struct RuleBasedOptions;  // its parameters, in the .cpp

class RuleBasedTranslator final : public Translator {
 public:
  explicit RuleBasedTranslator(const StageConfig& config);

  static PluginDescriptor describe();

  Plans translate(const TranslatorInputs& in, RunContext& ctx) override;

 private:
  explicit RuleBasedTranslator(RuleBasedOptions o);

  geometry::CategoryTable table_;
  double synonym_threshold_;
  double unknown_word_threshold_;
  double least_guess_;
  std::vector<Relation> near_preference_;
  std::vector<std::string> work_objects_;
  Ambiguity ambiguity_;
};

}  // namespace gopla::plugins::rule_based
