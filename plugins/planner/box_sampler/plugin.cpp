// Planner `box_sampler`: the paper's MLLM-box baseline, without the network.
// There the model answers a bounding box for the object and five points are
// drawn at random inside it; no geometry, no collision reasoning. Here the
// box is where the plans point: each plan's point is its anchor's footprint
// centre moved along the relation's direction by the footprint's half extent
// in that direction plus `margin` (the centre itself for `on`); the box is
// axis-aligned in the support frame, `box_size` wide, centred on the mean of
// those points (on the support's centre without plans). `points` poses are
// drawn uniformly in it, each with a random yaw, deterministic from `seed`;
// candidates stay in draw order and the first is returned, unchecked. Cost
// terms, when configured, are evaluated for the report only.
//
//   - id: plan
//     kind: planner
//     plugin: box_sampler
//     params: { points: 5, box_size: 0.2, margin: 0.1 }
#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "gopla/kernel/param_binding.hpp"
#include "gopla/kernel/plugin.hpp"
#include "gopla/placement/affordance_maps.hpp"
#include "gopla/placement/planner_support.hpp"
#include "gopla/stages/planner.hpp"
#include "gopla/types/relation.hpp"
#include "gopla/types/rng.hpp"

namespace gopla::plugins::box_sampler {

namespace {

// Where one plan points, in the support frame; empty when its anchor is not detected.
std::optional<Eigen::Vector2d> plan_point(const Plan& plan, const Detections& detections, double margin) {
  const Detection* anchor = detections.find(plan.anchor_id);
  if (anchor == nullptr) return std::nullopt;
  const Eigen::Vector2d centre = anchor->center.head<2>();
  const std::optional<double> angle = relation_angle(plan.relation);
  if (!angle) return centre;  // on: the anchor's centre
  const Eigen::Vector2d d(std::cos(*angle), std::sin(*angle));
  return centre + (placement::half_extent_along(*anchor, d) + margin) * d;
}

}  // namespace

// The planner's parameters, each declared once (gopla/kernel/param_binding.hpp).
struct BoxSamplerOptions {
  int points = 0;
  double box_size = 0;
  double margin = 0;
  std::uint64_t seed = 0;
};

const ParamBindings<BoxSamplerOptions>& box_sampler_params() {
  using O = BoxSamplerOptions;
  static const auto bindings =
      ParamBindings<O>()
          .bind(&O::points, ParamSpec::integer("points").def(5).range(1, 10000).describe(
                                "poses drawn in the box (paper: 5); the first is returned"))
          .bind(&O::box_size, ParamSpec::real("box_size")
                                  .def(0.2)
                                  .range(0.01, 10.0)
                                  .describe("side of the square box, axis-aligned in the support frame (m)"))
          .bind(&O::margin,
                ParamSpec::real("margin").def(0.1).range(0.0, 2.0).describe(
                    "a plan's point lies this far beyond its anchor's footprint along the relation (m)"))
          .bind_with<int>(ParamSpec::integer("seed").def(0).range(0, 1 << 30).describe("seed of the draw"),
                          [](O& o, int v) { o.seed = static_cast<std::uint64_t>(v); });
  return bindings;
}

class BoxSamplerPlanner final : public Planner {
 public:
  explicit BoxSamplerPlanner(const StageConfig& config)
      : Planner(config), options_(box_sampler_params().read(config.params)) {}

  static PluginDescriptor describe() {
    return box_sampler_params().declare(
        describe_kind("box_sampler", "1.0.0",
                      "baseline (the paper's MLLM box): random poses in an axis-aligned box around where "
                      "the plans point; no geometry, no collision check"));
  }

  Placement plan(const PlannerInputs& in, CostSet& costs, RunContext& /*ctx*/) override {
    const Eigen::Vector2d centre = box_centre(in);
    Rng rng(options_.seed);
    const double half = 0.5 * options_.box_size;
    PoseBatch poses;
    poses.poses.resize(options_.points, 3);
    for (int k = 0; k < options_.points; ++k) {
      const double x = centre.x() + rng.uniform(-half, half);
      const double y = centre.y() + rng.uniform(-half, half);
      const double a = rng.uniform(-std::numbers::pi, std::numbers::pi);
      poses.poses.row(k) << x, y, a;
    }
    Placement placement;
    placement.candidates = placement::candidates_in_draw_order(poses, costs);
    placement::choose_unchecked(placement, in, 0);
    return placement;
  }

 private:
  // The mean of the plans' points; the support extent's centre without any.
  [[nodiscard]] Eigen::Vector2d box_centre(const PlannerInputs& in) const {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    int n = 0;
    if (in.plans != nullptr) {
      for (const Plan& p : in.plans->items) {
        if (const auto point = plan_point(p, in.detections, options_.margin)) {
          sum += *point;
          ++n;
        }
      }
    }
    if (n > 0) return sum / n;
    return 0.5 * (in.detections.support_min + in.detections.support_max);
  }

  BoxSamplerOptions options_;
};

}  // namespace gopla::plugins::box_sampler

GOPLA_PLUGIN_LIBRARY(registrar) {
  registrar.add<gopla::plugins::box_sampler::BoxSamplerPlanner>();
}
