#include "rule_based_translator.hpp"

#include "gopla/kernel/error.hpp"
#include "handedness.hpp"
#include "object_info.hpp"
#include "parser.hpp"
#include "plan_builder.hpp"

namespace gopla::rule_based {

namespace {

std::vector<Relation> near_order(const std::string& first) {
  std::vector<Relation> order{*parse_relation(first)};
  for (Relation r : {Relation::Right, Relation::Left, Relation::Front, Relation::Behind}) {
    if (r != order.front()) order.push_back(r);
  }
  return order;
}

}  // namespace

RuleBasedTranslator::RuleBasedTranslator(const StageConfig& config)
    : table_(geometry::CategoryTable::load(config.params.has("categories")
                                               ? config.params.get<std::filesystem::path>("categories")
                                               : geometry::CategoryTable::default_file())),
      synonym_threshold_(config.params.get<double>("synonym_threshold")),
      unknown_word_threshold_(config.params.get<double>("unknown_word_threshold")),
      least_guess_(config.params.get<double>("least_guess")),
      near_preference_(near_order(config.params.get<std::string>("default_relation_for_near"))),
      work_objects_(config.params.get<std::vector<std::string>>("work_objects")),
      ambiguity_(config.params.get<std::string>("ambiguous") == "report" ? Ambiguity::Report
                                                                         : Ambiguity::NearestMiddle) {}

PluginDescriptor RuleBasedTranslator::describe() {
  ValueList work;
  for (const auto& w : default_work_objects()) work.emplace_back(w);
  return describe_kind(
             "rule_based", "1.0.0",
             "English instruction -> plans by phrase tables and scene geometry (no model, no network)")
      .param(ParamSpec::path("categories")
                 .describe("category table (names, aliases, WordNet senses, sizes); default: the project's "
                           "data/categories.yaml"))
      .param(
          ParamSpec::real("synonym_threshold")
              .def(0.55)
              .range(0.0, 1.0)
              .describe("a named category absent from the scene is replaced by the most similar present one "
                        "when WordNet similarity x size affinity reaches this ('cup' -> a mug)"))
      .param(ParamSpec::real("unknown_word_threshold")
                 .def(0.9)
                 .range(0.0, 1.0)
                 .describe("WordNet similarity a word outside the category table needs to stand for a scene "
                           "category ('goblet' -> a cup or glass; 'teapot' stays not found)"))
      .param(
          ParamSpec::real("least_guess")
              .def(0.05)
              .range(0.0, 1.0)
              .describe("when no detection is named as the category asked for, a recogniser's guess of at "
                        "least this lets a detection stand for it (the likeliest, with those at least half "
                        "as likely); below it the anchor is not found"))
      .param(
          ParamSpec::enumeration("default_relation_for_near", {"right", "left", "front", "behind"})
              .def("right")
              .describe("'next to' side when several sides have the same free room (then right, left, front, "
                        "behind)"))
      .param(
          ParamSpec::list("work_objects", ParamType::String)
              .def(work)
              .describe("handedness anchors by priority ('I am left-handed' -> left of the first present); "
                        "none present: the object nearest the support's centre"))
      .param(ParamSpec::enumeration("ambiguous", {"nearest_middle", "report"})
                 .def("nearest_middle")
                 .describe("a singular reference matching several objects ('the bowl' with two bowls): take "
                           "the one nearest the support's middle (noted in the rationale), or report: the "
                           "infeasible answer ambiguous_anchor listing them, so a robot can ask back"));
}

Plans RuleBasedTranslator::translate(const TranslatorInputs& in, RunContext& /*ctx*/) {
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
  const Resolver resolver(lexicon, in.detections, {synonym_threshold_, unknown_word_threshold_, least_guess_},
                          category, ambiguity_);
  BuildOptions options{near_preference_, work_objects_, object_planar_size(in.request, category, lexicon)};
  return build_plans(parsed, resolver, in.detections, options, instruction);
}

}  // namespace gopla::rule_based
