// Translator `reference`: plans copied from the arrangement of a reference
// scene instead of read from the instruction (the paper's multi-modal
// context, offline). The reference's graph gives the relations of the object
// to place (the reference object of the same category) to the objects near
// it; each reference anchor is mapped to a detection of the same class in the
// target scene (several: the nearest in position once the two scenes are
// aligned on the objects they share), and relations to objects the target
// lacks are dropped.
//
//   - id: translate
//     kind: translator
//     plugin: reference
//     params:
//       scene: reference/      # optional (a sample folder, a folder with layout.yaml, a layout YAML)
//       max_plans: 3           # the nearest anchors' relations
//       gap_limit: 0.25        # m: anchors whose footprint is at most this far from the object's
//       object_class: mug      # optional: the category to look for (default: the object's)
//
// The request's reference (Request::reference, `gopla place --reference DIR`)
// wins over `scene`; `rule_based` hands a request with one to this plugin.
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>

#include "gopla/kernel/error.hpp"
#include "gopla/kernel/param_binding.hpp"
#include "gopla/kernel/plugin.hpp"
#include "gopla/placement/object_source.hpp"
#include "gopla/stages/translator.hpp"
#include "reference_scene.hpp"

namespace gopla::plugins::reference {

namespace {

Eigen::Vector2d planar(const Detection& d) {
  return d.center.head<2>();
}

// The translator's parameters, each declared once (gopla/kernel/param_binding.hpp).
struct ReferenceOptions {
  std::filesystem::path scene;  // unset: empty, the request's reference only
  std::int64_t max_plans = 0;
  double gap_limit = 0;
  std::string object_class;  // unset: empty, the placed object's category
};

const ParamBindings<ReferenceOptions>& reference_params() {
  using O = ReferenceOptions;
  static const auto bindings =
      ParamBindings<O>()
          .bind(
              &O::scene,
              ParamSpec::path("scene").describe(
                  "the reference when the request has none (its reference wins): a generated sample folder, "
                  "a folder with layout.yaml, or a layout YAML"))
          .bind(
              &O::max_plans,
              ParamSpec::integer("max_plans")
                  .def(3)
                  .range(1, 9)
                  .describe(
                      "plans kept: the relations to the nearest reference anchors that the target scene has"))
          .bind(&O::gap_limit,
                ParamSpec::real("gap_limit")
                    .def(0.25)
                    .range(0.0, 10.0)
                    .describe("m: reference anchors whose footprint is at most this far from the object's"))
          .bind(
              &O::object_class,
              ParamSpec::string("object_class")
                  .describe(
                      "the category of the object in the reference (default: the placed object's category)"));
  return bindings;
}

class ReferenceTranslator final : public Translator {
 public:
  explicit ReferenceTranslator(const StageConfig& config)
      : ReferenceTranslator(reference_params().read(config.params)) {}

  static PluginDescriptor describe() {
    return reference_params().declare(
        describe_kind("reference", "1.0.0",
                      "plans copied from a reference scene's arrangement (its scene graph), anchors "
                      "matched to the detections by class"));
  }

  Plans translate(const TranslatorInputs& in, RunContext& /*ctx*/) override {
    // The request's reference wins over the configured one; it is read on each run, as the request's files
    // are.
    const bool from_request = !in.request.reference.empty();
    if (!from_request && !configured_) {
      throw InputError(
          "no reference arrangement: the request has none (gopla place --reference REF, or `reference:` "
          "in the request file) and the parameter 'scene' is not set");
    }
    const std::filesystem::path& scene = from_request ? in.request.reference : scene_;
    const ReferenceScene from_file = from_request ? read_reference_scene(scene) : ReferenceScene{};
    const ReferenceScene& reference = from_request ? from_file : *configured_;
    const std::string category =
        !object_class_.empty() ? object_class_ : placement::object_model_for(in.request)->category;
    const int object_id = reference_object(reference, category, in.detections);
    const Eigen::Vector2d shift = alignment(reference, in.detections, category);
    Plans plans;
    plans.translator = "reference";
    std::ostringstream why;
    why << "reference " << scene.string() << ": " << category << " #" << object_id;
    std::set<int> used;
    for (const ReferenceRelation& r : reference_relations(reference, object_id, gap_limit_)) {
      if (plans.items.size() >= max_plans_) break;
      const Detection* match = nearest(in.detections, r.plan.anchor_class, r.anchor_position + shift, used);
      if (match == nullptr) {
        plans.notes.push_back("the target scene has no " + r.plan.anchor_class + " (reference #" +
                              std::to_string(r.plan.anchor_id) + "): relation '" +
                              std::string(to_string(r.plan.relation)) + "' dropped");
        continue;
      }
      used.insert(match->id);
      plans.items.push_back({match->id, match->class_name, r.plan.relation});
      why << (plans.items.size() == 1 ? " " : ", ") << to_string(r.plan.relation) << " of "
          << r.plan.anchor_class << " #" << r.plan.anchor_id << " -> #" << match->id;
    }
    if (plans.items.empty()) {
      throw InfeasibleError("anchor_not_found", "reference " + scene.string() +
                                                    ": none of the objects near the " + category +
                                                    " in the reference is in the scene");
    }
    plans.rationale = why.str();
    return plans;
  }

 private:
  explicit ReferenceTranslator(ReferenceOptions o)
      : scene_(std::move(o.scene)),
        max_plans_(static_cast<std::size_t>(o.max_plans)),
        gap_limit_(o.gap_limit),
        object_class_(std::move(o.object_class)) {
    // Read now, so that a bad `scene` fails validation rather than the first run.
    if (!scene_.empty()) configured_ = read_reference_scene(scene_);
  }

  // The reference object to place: a sample's own object, else the one of the
  // category that the target scene lacks most (farthest from its detections
  // of that class), else the first.
  static int reference_object(const ReferenceScene& reference, const std::string& category,
                              const Detections& detections) {
    const std::vector<geometry::LayoutObject>& objects = reference.layout.objects;
    if (reference.sample_object) {
      for (const geometry::LayoutObject& o : objects)
        if (o.id == *reference.sample_object && o.category == category) return o.id;
    }
    const Eigen::Vector2d shift = alignment(reference, detections, category);
    int best = 0;
    double best_gap = -1;
    for (const geometry::LayoutObject& o : objects) {
      if (o.category != category) continue;
      double gap = std::numeric_limits<double>::max();
      for (const Detection& d : detections.items)
        if (d.class_name == category) gap = std::min(gap, (planar(d) - (o.position + shift)).norm());
      if (gap > best_gap) {
        best_gap = gap;
        best = o.id;
      }
    }
    if (best == 0) {
      throw InputError(reference.layout_file.string() + ": the reference has no " + category +
                       " (the object to place)");
    }
    return best;
  }

  // Target-support minus reference-viewer position, averaged over the classes
  // both scenes hold exactly once (other than the object's): the two frames
  // share their axes but not their origins.
  static Eigen::Vector2d alignment(const ReferenceScene& reference, const Detections& detections,
                                   const std::string& category) {
    std::map<std::string, std::vector<Eigen::Vector2d>> ref, target;
    for (const geometry::LayoutObject& o : reference.layout.objects) ref[o.category].push_back(o.position);
    for (const Detection& d : detections.items) target[d.class_name].push_back(planar(d));
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    int n = 0;
    for (const auto& [name, positions] : ref) {
      const auto t = target.find(name);
      if (name == category || positions.size() != 1 || t == target.end() || t->second.size() != 1) continue;
      sum += t->second.front() - positions.front();
      ++n;
    }
    return n > 0 ? Eigen::Vector2d(sum / n) : Eigen::Vector2d::Zero();
  }

  static const Detection* nearest(const Detections& detections, const std::string& class_name,
                                  const Eigen::Vector2d& at, const std::set<int>& used) {
    const Detection* best = nullptr;
    for (const Detection& d : detections.items) {
      if (d.class_name != class_name || used.count(d.id) != 0) continue;
      if (best == nullptr || (planar(d) - at).norm() < (planar(*best) - at).norm()) best = &d;
    }
    return best;
  }

  std::filesystem::path scene_;
  std::size_t max_plans_;
  double gap_limit_;
  std::string object_class_;
  std::optional<ReferenceScene> configured_;  // read from `scene`, when set
};

}  // namespace

}  // namespace gopla::plugins::reference

GOPLA_PLUGIN_LIBRARY(registrar) {
  registrar.add<gopla::plugins::reference::ReferenceTranslator>();
}
