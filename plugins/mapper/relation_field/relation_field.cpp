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

#include "gopla/kernel/plugin.hpp"
#include "gopla/plugins/affordance_maps.hpp"
#include "gopla/plugins/object_source.hpp"
#include "gopla/plugins/placement_geometry.hpp"
#include "gopla/stages/mapper.hpp"
#include "gopla/types/scene.hpp"

namespace gopla::plugins {

class RelationFieldMapper final : public Mapper {
 public:
  explicit RelationFieldMapper(const StageConfig& config)
      : points_(config.params.get<int>("points")),
        radius_(config.params.get<double>("radius")),
        exponent_(config.params.get<double>("exponent")),
        crop_margin_(config.params.get<double>("crop_margin")),
        stride_(config.params.get<int>("stride")),
        seed_(static_cast<std::uint64_t>(config.params.get<int>("seed"))) {
    target_.gap = config.params.get<double>("gap");
    target_.gap_scale = config.params.get<double>("gap_scale");
    coarse_ = coarse_options(config.params, seed_);
  }

  static PluginDescriptor describe() {
    // The coarse-map parameters sit where they always stood in the listing.
    PluginDescriptor d = with_coarse_params(
        describe_kind("relation_field", "1.0.0",
                      "analytic affordance around each plan's target position, composed fine and coarse")
            .param(ParamSpec::integer("points")
                       .def(2048)
                       .range(16, 1 << 20)
                       .describe("scene points (farthest-point sampled)"))
            .param(ParamSpec::real("radius").def(0.2).range(0.01, 2.0).describe(
                "R of the label 1 - min(d^e, R)/R (m)"))
            .param(ParamSpec::real("exponent")
                       .def(0.95)
                       .range(0.1, 4.0)
                       .describe("e of the label (distance in mm)"))
            .param(ParamSpec::real("gap").def(0.03).range(0.0, 1.0).describe(
                "free space between anchor and object (m)"))
            .param(ParamSpec::real("gap_scale")
                       .def(0.1)
                       .range(0.0, 2.0)
                       .describe("extra gap per metre of the anchor's footprint diagonal")));
    return std::move(d)
        .param(ParamSpec::real("crop_margin")
                   .def(0.05)
                   .range(0.0, 2.0)
                   .describe("scene points kept this far beyond the support's extent (m)"))
        .param(ParamSpec::integer("stride").def(4).range(1, 64).describe(
            "farthest-point sampling over every stride-th scene point (1 = all)"))
        .param(
            ParamSpec::integer("seed").def(0).range(0, 1 << 30).describe("seed of the sampling and k-means"));
  }

  AffordanceField map(const MapperInputs& in, RunContext& ctx) override {
    if (in.plans == nullptr || in.plans->items.empty()) throw InputError("relation_field: no plan to map");
    const Scene& scene = scene_of(in.detections, "relation_field");
    const Eigen::Vector3d object_size = object_model_for(in.request)->size().cast<double>();
    AffordanceField field;
    field.points = workspace_points(scene, in.detections, points_, crop_margin_, 0.02, 0.6, seed_, stride_);
    ctx.check();
    for (const Plan& plan : in.plans->items) {
      const Detection* anchor = in.detections.find(plan.anchor_id);
      if (anchor == nullptr) {
        throw InfeasibleError("anchor_not_found", "relation_field: plan anchor " +
                                                      std::to_string(plan.anchor_id) + " is not detected");
      }
      const Eigen::Vector3d target = relation_target(*anchor, plan.relation, object_size, target_);
      Eigen::VectorXd values(field.size());
      for (Eigen::Index i = 0; i < field.size(); ++i) {
        values(i) = affordance_label((field.points.col(i) - target).norm(), radius_, exponent_);
      }
      field.per_plan.push_back(std::move(values));
    }
    field.composed = compose_fine(field.per_plan);
    CoarseMap coarse = compose_coarse(field.points, field.composed, coarse_);
    field.coarse = std::move(coarse.values);
    field.centers = std::move(coarse.centers);
    return field;
  }

 private:
  int points_;
  double radius_, exponent_, crop_margin_;
  int stride_;
  std::uint64_t seed_;
  TargetOptions target_;
  CoarseOptions coarse_;
};

}  // namespace gopla::plugins

GOPLA_PLUGIN_LIBRARY(registrar) {
  registrar.add<gopla::plugins::RelationFieldMapper>();
}
