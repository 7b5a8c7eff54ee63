// Two third-party gopla plugins in one library, built out of tree against an
// installed gopla (see CMakeLists.txt next to this file):
//
//   translator `handedness`: "I am left-handed, help me place the pen" ->
//       place the object on the person's hand side of an anchor object.
//
//         - id: translate
//           kind: translator
//           plugin: handedness
//           params: { anchor: keyboard, diagonal: true }
//
//   cost `edge_clearance`: penalises poses closer than `margin` to the edge of
//       the support surface (and, more steeply, poses off it).
//
//         costs:
//           - { plugin: edge_clearance, weight: 200, params: { margin: 0.05 } }
#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

#include "gopla/kernel/param_binding.hpp"  // gopla::ParamBindings
#include "gopla/kernel/plugin.hpp"         // GOPLA_PLUGIN_LIBRARY
#include "gopla/stages/cost_term.hpp"      // gopla::CostTerm
#include "gopla/stages/translator.hpp"     // gopla::Translator

namespace handedness {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool mentions_any(const std::string& text, const std::vector<std::string>& words) {
  return std::any_of(words.begin(), words.end(),
                     [&](const std::string& w) { return text.find(lower(w)) != std::string::npos; });
}

}  // namespace

// ---------------------------------------------------------------- translator

// The translator's parameters: one field each.
struct HandednessOptions {
  std::string anchor;
  std::string hand;  // auto, left or right
  bool diagonal = false;
  std::vector<std::string> left_words, right_words;
};

// Each parameter declared once, bound to its field: describe() lists these
// declarations (what `gopla plugins` and the schema show), the constructor
// reads the values through them, so a name is never written twice.
const gopla::ParamBindings<HandednessOptions>& handedness_params() {
  using gopla::ParamSpec;
  using gopla::ParamType;
  using gopla::ValueList;
  using O = HandednessOptions;
  static const auto bindings =
      gopla::ParamBindings<O>()
          .bind(&O::anchor,
                ParamSpec::string("anchor").mandatory().describe("class of the anchor object, e.g. keyboard"))
          .bind(&O::hand, ParamSpec::enumeration("hand", {"auto", "left", "right"})
                              .def("auto")
                              .describe("auto: read it from the instruction"))
          .bind(&O::diagonal,
                ParamSpec::boolean("diagonal")
                    .def(false)
                    .describe("use left-front / right-front (nearer the person) instead of left / right"))
          .bind(&O::left_words, ParamSpec::list("left_words", ParamType::String)
                                    .def(ValueList{"left-handed", "left handed", "lefty", "left hand"})
                                    .describe("phrases that mean the left hand"))
          .bind(&O::right_words, ParamSpec::list("right_words", ParamType::String)
                                     .def(ValueList{"right-handed", "right handed", "righty", "right hand"})
                                     .describe("phrases that mean the right hand"));
  return bindings;
}

class HandednessTranslator final : public gopla::Translator {
 public:
  // Parameters arrive validated and typed, defaults filled in: read them once here.
  explicit HandednessTranslator(const gopla::StageConfig& config)
      : options_(handedness_params().read(config.params)) {}

  // The descriptor: kind, name, version, one-line doc, then the parameters.
  // Ports come from Translator::describe_kind (in: request, detections; out: plans).
  static gopla::PluginDescriptor describe() {
    return handedness_params().declare(describe_kind(
        "handedness", "1.0.0", "the person's hand side of an anchor object (out-of-tree example)"));
  }

  gopla::Plans translate(const gopla::TranslatorInputs& in, gopla::RunContext& /*ctx*/) override {
    std::string hand = options_.hand;
    if (hand == "auto") {
      const std::string text = lower(in.request.instruction);
      const bool left = mentions_any(text, options_.left_words);
      const bool right = mentions_any(text, options_.right_words);
      if (left == right) {
        // Bad input, not a bug: InputError makes `gopla run` exit with status 2.
        throw gopla::InputError("instruction '" + in.request.instruction + "' says " +
                                (left ? "both hands" : "no hand") + "; set the parameter hand: left|right");
      }
      hand = left ? "left" : "right";
    }

    const gopla::Detection* anchor = nullptr;
    for (const auto& d : in.detections.items) {
      if (lower(d.class_name) == lower(options_.anchor)) {
        anchor = &d;
        break;
      }
    }
    if (anchor == nullptr) {
      std::string classes;
      for (const auto& d : in.detections.items) classes += (classes.empty() ? "" : ", ") + d.class_name;
      throw gopla::InputError("no '" + options_.anchor +
                              "' in the scene (objects: " + (classes.empty() ? "none" : classes) + ")");
    }

    using gopla::Relation;
    const bool diagonal = options_.diagonal;
    const Relation relation = hand == "left" ? (diagonal ? Relation::LeftFront : Relation::Left)
                                             : (diagonal ? Relation::RightFront : Relation::Right);
    gopla::Plans plans;
    plans.translator = "handedness";
    plans.rationale =
        hand + "-handed: " + std::string(gopla::to_string(relation)) + " of the " + anchor->class_name;
    plans.items.push_back({anchor->id, anchor->class_name, relation});
    return plans;
  }

 private:
  HandednessOptions options_;
};

// ----------------------------------------------------------------- cost term

struct EdgeClearanceOptions {
  double margin = 0;
};

const gopla::ParamBindings<EdgeClearanceOptions>& edge_clearance_params() {
  static const auto bindings = gopla::ParamBindings<EdgeClearanceOptions>().bind(
      &EdgeClearanceOptions::margin,
      gopla::ParamSpec::real("margin")
          .def(0.05)
          .range(0.001, 0.5)
          .describe("distance from the edge (m) below which the cost rises from 0 to 1"));
  return bindings;
}

class EdgeClearanceCost final : public gopla::CostTerm {
 public:
  explicit EdgeClearanceCost(const gopla::StageConfig& config)
      : margin_(edge_clearance_params().read(config.params).margin) {}

  static gopla::PluginDescriptor describe() {
    return edge_clearance_params().declare(describe_kind(
        "edge_clearance", "1.0.0", "keeps poses away from the support's edge (out-of-tree example)"));
  }

  // Once per planning call, before any evaluate(): keep what evaluate() needs.
  void prepare(const gopla::PlannerInputs& in, gopla::RunContext& /*ctx*/) override {
    lo_ = in.detections.support_min;
    hi_ = in.detections.support_max;
    if (!((hi_ - lo_).array() > 0).all()) {
      throw gopla::InputError("edge_clearance: the detector reported no support surface extent");
    }
  }

  // Unweighted cost per pose (CostSet applies `weight` and skips the term when
  // `enabled: false`); gradient d cost / d(x, y, yaw) when asked for. The
  // batch also carries each pose's resting height, unused here.
  void evaluate(const gopla::CostBatch& batch, gopla::CostOutput& out) override {
    for (Eigen::Index i = 0; i < batch.size(); ++i) {
      const double x = batch.poses.poses(i, 0);
      const double y = batch.poses.poses(i, 1);
      // Signed distance to each of the four edges, positive inside.
      const double d[4] = {x - lo_.x(), hi_.x() - x, y - lo_.y(), hi_.y() - y};
      const int k = static_cast<int>(std::min_element(d, d + 4) - d);
      const double nearest = d[k];
      if (nearest >= margin_) continue;  // outputs arrive zeroed
      // 0 at the margin, 1 on the edge, growing linearly beyond it.
      out.cost(i) = (margin_ - nearest) / margin_;
      if (out.gradient != nullptr) {
        // d nearest / d x is +1 for the low x edge, -1 for the high one, etc.
        const double sign[4] = {1, -1, 1, -1};
        (*out.gradient)(i, k < 2 ? 0 : 1) = -sign[k] / margin_;
      }
    }
  }

 private:
  double margin_;
  Eigen::Vector2d lo_ = Eigen::Vector2d::Zero(), hi_ = Eigen::Vector2d::Zero();
};

}  // namespace handedness

// The library's one entry point: register every plugin class it holds.
GOPLA_PLUGIN_LIBRARY(registrar) {
  registrar.add<handedness::HandednessTranslator>();
  registrar.add<handedness::EdgeClearanceCost>();
}
