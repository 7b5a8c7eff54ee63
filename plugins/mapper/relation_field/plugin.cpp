// Mapper `relation_field`: the analytic spatial mapper. For each plan, a
// per-point affordance on the scene cloud around the plan's target position
// (offset from the anchor's footprint in the relation's direction, at a
// distance set by the anchor's and the object's sizes), shaped like the
// training labels of DESIGN §7; then the paper's composition: the fine map
// (guidance) and the coarse map (k-means centres, hypotheses).
//
//   - id: map
//     kind: mapper
//     plugin: relation_field
//     params: { points: 2048, radius: 0.2, gap: 0.03, clusters: 2 }
#include <string>

#include "gopla/kernel/param_binding.hpp"
#include "gopla/kernel/plugin.hpp"
#include "gopla/placement/affordance_maps.hpp"
#include "gopla/placement/object_source.hpp"
#include "gopla/placement/placement_geometry.hpp"
#include "gopla/stages/mapper.hpp"
#include "gopla/types/scene.hpp"

namespace gopla::plugins::relation_field {

// The mapper's parameters, each declared once (gopla/kernel/param_binding.hpp);
// the coarse-map group sits where it always stood in the listing.
struct RelationFieldOptions {
  int points = 0;
  double radius = 0;
  double exponent = 0;
  placement::TargetOptions target;
  placement::CoarseOptions coarse;
  placement::SceneSampling sampling;
};

const ParamBindings<RelationFieldOptions>& relation_field_params() {
  using O = RelationFieldOptions;
  static const auto bindings = placement::with_scene_sampling(
      ParamBindings<O>()
          .bind(&O::points, ParamSpec::integer("points")
                                .def(2048)
                                .range(16, 1 << 20)
                                .describe("scene points (farthest-point sampled)"))
          .bind(&O::radius, ParamSpec::real("radius").def(0.2).range(0.01, 2.0).describe(
                                "R of the label 1 - min(d^e, R)/R (m)"))
          .bind(&O::exponent, ParamSpec::real("exponent")
                                  .def(0.95)
                                  .range(0.1, 4.0)
                                  .describe("e of the label (distance in mm)"))
          .bind_with<double>(ParamSpec::real("gap").def(0.03).range(0.0, 1.0).describe(
                                 "free space between anchor and object (m)"),
                             [](O& o, double v) { o.target.gap = v; })
          .bind_with<double>(ParamSpec::real("gap_scale")
                                 .def(0.1)
                                 .range(0.0, 2.0)
                                 .describe("extra gap per metre of the anchor's footprint diagonal"),
                             [](O& o, double v) { o.target.gap_scale = v; })
          .include(&O::coarse, placement::coarse_params()));
  return bindings;
}

class RelationFieldMapper final : public Mapper {
 public:
  explicit RelationFieldMapper(const StageConfig& config)
      : options_(relation_field_params().read(config.params)) {}

  static PluginDescriptor describe() {
    return relation_field_params().declare(
        describe_kind("relation_field", "1.0.0",
                      "analytic affordance around each plan's target position, composed fine and coarse"));
  }

  AffordanceField map(const MapperInputs& in, RunContext& ctx) override {
    if (in.plans == nullptr || in.plans->items.empty()) throw InputError("relation_field: no plan to map");
    const Scene& scene = placement::scene_of(in.detections, "relation_field");
    const Eigen::Vector3d object_size = placement::object_model_for(in.request)->size().cast<double>();
    AffordanceField field;
    field.points = placement::workspace_points(scene, in.detections, options_.points, options_.sampling);
    ctx.check();
    for (const Plan& plan : in.plans->items) {
      const Detection* anchor = in.detections.find(plan.anchor_id);
      if (anchor == nullptr) {
        throw InfeasibleError("anchor_not_found", "relation_field: plan anchor " +
                                                      std::to_string(plan.anchor_id) + " is not detected");
      }
      const Eigen::Vector3d target =
          placement::relation_target(*anchor, plan.relation, object_size, options_.target);
      Eigen::VectorXd values(field.size());
      for (Eigen::Index i = 0; i < field.size(); ++i) {
        values(i) =
            affordance_label((field.points.col(i) - target).norm(), options_.radius, options_.exponent);
      }
      field.per_plan.push_back(std::move(values));
    }
    field.composed = placement::compose_fine(field.per_plan);
    placement::CoarseMap coarse = compose_coarse(field.points, field.composed, options_.coarse);
    field.coarse = std::move(coarse.values);
    field.centers = std::move(coarse.centers);
    return field;
  }

 private:
  RelationFieldOptions options_;
};

}  // namespace gopla::plugins::relation_field

GOPLA_PLUGIN_LIBRARY(registrar) {
  registrar.add<gopla::plugins::relation_field::RelationFieldMapper>();
}
