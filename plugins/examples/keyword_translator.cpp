// Example translator: one relation phrase + one anchor class named in the instruction.
//
//   - { id: translate, kind: translator, plugin: keyword }
#include <algorithm>
#include <cctype>
#include <vector>

#include "example_plugins.hpp"
#include "gopla/kernel/param_binding.hpp"

namespace gopla::plugins::examples {

namespace {
std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// Longest phrases first so that "behind and to the left" wins over "left".
const std::vector<std::pair<std::string, Relation>>& phrases() {
  static const std::vector<std::pair<std::string, Relation>> table{
      {"behind and to the left", Relation::LeftBehind},
      {"behind and to the right", Relation::RightBehind},
      {"in front and to the left", Relation::LeftFront},
      {"in front and to the right", Relation::RightFront},
      {"left front", Relation::LeftFront},
      {"right front", Relation::RightFront},
      {"left behind", Relation::LeftBehind},
      {"right behind", Relation::RightBehind},
      {"on top of", Relation::On},
      {"in front of", Relation::Front},
      {"behind", Relation::Behind},
      {"left", Relation::Left},
      {"right", Relation::Right},
      {"front", Relation::Front},
      {" on ", Relation::On}};
  return table;
}

// Each parameter declared once: describe() shows it, the constructor reads it.
const ParamBindings<KeywordTranslator::Options>& keyword_params() {
  using O = KeywordTranslator::Options;
  static const auto bindings = ParamBindings<O>().bind(
      &O::any_anchor,
      ParamSpec::boolean("any_anchor")
          .def(false)
          .describe("if no object is named, anchor to the first detection instead of failing"));
  return bindings;
}
}  // namespace

KeywordTranslator::KeywordTranslator(const StageConfig& config)
    : options_(keyword_params().read(config.params)) {}

PluginDescriptor KeywordTranslator::describe() {
  return keyword_params().declare(describe_kind(
      "keyword", "1.0.0", "one relation phrase and one anchor class from the instruction (example)"));
}

Plans KeywordTranslator::translate(const TranslatorInputs& in, RunContext& /*ctx*/) {
  // A translator that cannot read the request's reference says so, rather than place by the instruction.
  if (!in.request.reference.empty())
    throw InputError(
        "keyword reads only the instruction, not a reference arrangement; use the translator "
        "rule_based, reference or openai");
  std::string text = " ";
  text += lower(in.request.instruction) + " ";
  Plans plans;
  plans.translator = "keyword";
  std::optional<Relation> relation;
  for (const auto& [phrase, r] : phrases()) {
    if (text.find(phrase) != std::string::npos) {
      relation = r;
      plans.rationale = "phrase '" + phrase + "'";
      break;
    }
  }
  if (!relation) {
    throw InputError("instruction '" + in.request.instruction +
                     "' names no relation (left, right, in front of, behind, on, or a diagonal)");
  }
  const Detection* anchor = nullptr;
  std::size_t earliest = std::string::npos;
  for (const auto& d : in.detections.items) {
    const auto at = text.find(lower(d.class_name));
    if (at != std::string::npos && at < earliest) {
      earliest = at;
      anchor = &d;
    }
  }
  if (anchor == nullptr && options_.any_anchor && !in.detections.items.empty())
    anchor = &in.detections.items.front();
  if (anchor == nullptr) {
    std::string names;
    for (const auto& d : in.detections.items) names += (names.empty() ? "" : ", ") + d.class_name;
    throw InputError("instruction '" + in.request.instruction + "' names none of the objects in the scene (" +
                     (names.empty() ? "none" : names) + ")");
  }
  plans.items.push_back({anchor->id, anchor->class_name, *relation});
  plans.rationale += ", anchor '" + anchor->class_name + "'";
  return plans;
}

}  // namespace gopla::plugins::examples
