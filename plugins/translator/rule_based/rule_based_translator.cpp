#include "rule_based_translator.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gopla/kernel/error.hpp"
#include "gopla/kernel/param_binding.hpp"
#include "handedness.hpp"
#include "object_info.hpp"
#include "parser.hpp"
#include "plan_builder.hpp"

namespace gopla::plugins::rule_based {

namespace {

std::vector<Relation> near_order(const std::string& first) {
  std::vector<Relation> order{*parse_relation(first)};
  for (Relation r : {Relation::Right, Relation::Left, Relation::Front, Relation::Behind}) {
    if (r != order.front()) order.push_back(r);
  }
  return order;
}

}  // namespace

// The translator's parameters, each declared once (gopla/kernel/param_binding.hpp).
struct RuleBasedOptions {
  std::optional<std::filesystem::path> categories;  // unset: the project's table
  double synonym_threshold = 0;
  double unknown_word_threshold = 0;
  double least_guess = 0;
  bool similar_guesses = false;
  std::vector<Relation> near_preference;  // default_relation_for_near first, then the others
  std::vector<std::string> work_objects;
  Ambiguity ambiguity = Ambiguity::NearestMiddle;
};

namespace {

const ParamBindings<RuleBasedOptions>& rule_based_params() {
  using O = RuleBasedOptions;
  static const auto bindings = [] {
    ValueList work;
    for (const auto& w : default_work_objects()) work.emplace_back(w);
    return ParamBindings<O>()
        .bind(&O::categories,
              ParamSpec::path("categories")
                  .describe("category table (names, aliases, WordNet senses, sizes); default: the project's "
                            "data/categories.yaml"))
        .bind(&O::synonym_threshold,
              ParamSpec::real("synonym_threshold")
                  .def(0.55)
                  .range(0.0, 1.0)
                  .describe(
                      "a named category absent from the scene is replaced by the most similar present one "
                      "when WordNet similarity x size affinity reaches this ('cup' -> a mug)"))
        .bind(&O::unknown_word_threshold,
              ParamSpec::real("unknown_word_threshold")
                  .def(0.9)
                  .range(0.0, 1.0)
                  .describe("WordNet similarity a word outside the category table needs to stand for a scene "
                            "category ('goblet' -> a cup or glass; 'teapot' stays not found)"))
        .bind(
            &O::least_guess,
            ParamSpec::real("least_guess")
                .def(0.05)
                .range(0.0, 1.0)
                .describe("when no detection is named as the category asked for, a recogniser's guess of at "
                          "least this lets a detection stand for it (the likeliest, with those at least half "
                          "as likely); below it the anchor is not found"))
        .bind(&O::similar_guesses,
              ParamSpec::boolean("similar_guesses")
                  .def(false)
                  .describe("when no detection is named as the category asked for, a guess of a similar "
                            "category counts too, weighed by its similarity (synonym_threshold's measure), "
                            "before least_guess is applied"))
        .bind_with<std::string>(
            ParamSpec::enumeration("default_relation_for_near", {"right", "left", "front", "behind"})
                .def("right")
                .describe(
                    "'next to' side when several sides have the same free room (then right, left, front, "
                    "behind)"),
            [](O& o, const std::string& v) { o.near_preference = near_order(v); })
        .bind(
            &O::work_objects,
            ParamSpec::list("work_objects", ParamType::String)
                .def(work)
                .describe("handedness anchors by priority ('I am left-handed' -> left of the first present); "
                          "none present: the object nearest the support's centre"))
        .bind_with<std::string>(
            ParamSpec::enumeration("ambiguous", {"nearest_middle", "report"})
                .def("nearest_middle")
                .describe("a singular reference matching several objects ('the bowl' with two bowls): take "
                          "the one nearest the support's middle (noted in the rationale), or report: the "
                          "infeasible answer ambiguous_anchor listing them, so a robot can ask back"),
            [](O& o, const std::string& v) {
              o.ambiguity = v == "report" ? Ambiguity::Report : Ambiguity::NearestMiddle;
            });
  }();
  return bindings;
}

}  // namespace

RuleBasedTranslator::RuleBasedTranslator(const StageConfig& config)
    : RuleBasedTranslator(rule_based_params().read(config.params)) {
  reference_ = config.nested_stage<Translator>("reference");
}

RuleBasedTranslator::RuleBasedTranslator(RuleBasedOptions o)
    : table_(geometry::CategoryTable::load(o.categories ? *o.categories
                                                        : geometry::CategoryTable::default_file())),
      synonym_threshold_(o.synonym_threshold),
      unknown_word_threshold_(o.unknown_word_threshold),
      least_guess_(o.least_guess),
      similar_guesses_(o.similar_guesses),
      near_preference_(std::move(o.near_preference)),
      work_objects_(std::move(o.work_objects)),
      ambiguity_(o.ambiguity) {}

PluginDescriptor RuleBasedTranslator::describe() {
  return rule_based_params()
      .declare(describe_kind(
          "rule_based", "1.0.0",
          "English instruction -> plans by phrase tables and scene geometry (no model, no network)"))
      .nested_slot({"reference", kinds::kTranslator, "reference",
                    "the translator a request with a reference arrangement (Request::reference) goes to, "
                    "instead of the instruction"});
}

Plans RuleBasedTranslator::translate(const TranslatorInputs& in, RunContext& ctx) {
  if (!in.request.reference.empty()) {
    // The reference says where the object goes; the instruction, if any, is not read.
    if (!reference_) {
      throw InputError("the request has a reference arrangement (" + in.request.reference.string() +
                       "), but the nested stage 'reference' that reads it is empty (reference: none, or its "
                       "plugin is not installed)");
    }
    return reference_->translate(in, ctx);
  }
  const std::string& instruction = in.request.instruction;
  const Tokens tokens = tokenize(instruction);
  bool words = false;
  for (const auto& t : tokens) words = words || !is_boundary(t);
  if (!words) {
    throw InputError(
        "the instruction is empty; expected where to put the object, e.g. 'put the pen to the left of the "
        "mug'");
  }
  const Lexicon lexicon(table_, in.detections);
  const ReferenceContext context{lexicon, [&](const std::string& category) {
                                   std::size_t n = 0;
                                   for (const auto& d : in.detections.items)
                                     n += lexicon.canonical(d.class_name) == category;
                                   return n;
                                 }};
  const ParsedInstruction parsed = parse_instruction(tokens, context);
  // The object's category: the request's, else the first object word before the first clause.
  std::string category = object_category(in.request, lexicon);
  if (category.empty()) {
    const std::size_t first_clause = parsed.clauses.empty() || parsed.clauses.front().anchors.empty()
                                         ? tokens.size()
                                         : parsed.clauses.front().anchors.front().begin;
    for (const auto& m : parsed.mentions) {
      if (m.known && m.begin < first_clause) {
        category = m.category;
        break;
      }
    }
  }
  const Resolver resolver(lexicon, in.detections,
                          {synonym_threshold_, unknown_word_threshold_, least_guess_, similar_guesses_},
                          category, ambiguity_);
  BuildOptions options{near_preference_, work_objects_, object_planar_size(in.request, category, lexicon)};
  return build_plans(parsed, resolver, in.detections, options, instruction);
}

}  // namespace gopla::plugins::rule_based
