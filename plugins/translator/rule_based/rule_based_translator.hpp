// The rule-based English translator: instruction + detections -> plans, with
// no model and no network. A request with a reference arrangement goes to its
// nested translator `reference` instead. See docs/plugins/translators.md for
// what it reads. The plugin's YAML stanza is at the top of plugin.cpp.
#pragma once

#include <memory>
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
  bool similar_guesses_;
  std::vector<Relation> near_preference_;
  std::vector<std::string> work_objects_;
  Ambiguity ambiguity_;
  std::shared_ptr<Translator> reference_;  // nested: plans from a request's reference; null when empty
};

}  // namespace gopla::plugins::rule_based
