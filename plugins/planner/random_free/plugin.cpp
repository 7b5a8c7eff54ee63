// Planner `random_free`: the no-semantics baseline, a random collision-free
// spot on the support. `hypotheses` poses (x, y, yaw) are drawn uniformly
// over the support's extent, deterministic from `seed`, and validated in draw
// order with the exact check; the first that passes is returned,
// "no_free_space" when none does. The plans and the affordance map are
// ignored (the object rests on the plane; an `on` plan is not followed). Cost
// terms, when configured, are evaluated for the report only.
//
//   - id: plan
//     kind: planner
//     plugin: random_free
//     params: { hypotheses: 200 }
#include <numbers>
#include <random>

#include <Eigen/Core>

#include "gopla/kernel/error.hpp"
#include "gopla/kernel/param_binding.hpp"
#include "gopla/kernel/plugin.hpp"
#include "gopla/placement/planner_support.hpp"
#include "gopla/stages/planner.hpp"
#include "gopla/types/rng.hpp"

namespace gopla::plugins::random_free {

// The planner's parameters, each declared once (gopla/kernel/param_binding.hpp).
// Not check_params(): the check here has no exact_check nor on_unsatisfiable
// and max_checked counts in draw order, so these are declared here.
struct RandomFreeOptions {
  int hypotheses = 0;
  placement::ValidationOptions validation;
  int keep = 0;
  std::uint64_t seed = 0;
};

const ParamBindings<RandomFreeOptions>& random_free_params() {
  using O = RandomFreeOptions;
  static const auto bindings =
      ParamBindings<O>()
          .bind(&O::hypotheses, ParamSpec::integer("hypotheses")
                                    .def(200)
                                    .range(1, 100000)
                                    .describe("poses drawn uniformly over the support's extent"))
          .bind_with<double>(ParamSpec::real("tolerance")
                                 .def(0.01)
                                 .range(0.0, 0.1)
                                 .describe("exact check: object points this close to the scene collide (m)"),
                             [](O& o, double v) { o.validation.tolerance = v; })
          .bind_with<int>(ParamSpec::integer("max_checked")
                              .def(1000)
                              .range(1, 100000)
                              .describe("candidates checked exactly, in draw order"),
                          [](O& o, int v) { o.validation.max_checked = v; })
          .bind(&O::keep, ParamSpec::integer("keep").def(10).range(1, 100000).describe("candidates reported"))
          .bind_with<int>(ParamSpec::integer("seed").def(0).range(0, 1 << 30).describe("seed of the draw"),
                          [](O& o, int v) { o.seed = static_cast<std::uint64_t>(v); });
  return bindings;
}

class RandomFreePlanner final : public Planner {
 public:
  explicit RandomFreePlanner(const StageConfig& config)
      : Planner(config), options_(random_free_params().read(config.params)) {}

  static PluginDescriptor describe() {
    return random_free_params().declare(
        describe_kind("random_free", "1.0.0",
                      "baseline: a random collision-free pose on the support, no semantics (plans and "
                      "affordance map ignored)"));
  }

  Placement plan(const PlannerInputs& in, CostSet& costs, RunContext& /*ctx*/) override {
    // No semantics: neither the plans nor the map reach the search or the check.
    const PlannerInputs bare{in.request, in.detections, nullptr, nullptr};
    if (auto early = placement::infeasible_before_search(bare)) return *early;
    const Eigen::Vector2d lo = in.detections.support_min, hi = in.detections.support_max;
    if (!((hi - lo).array() > 0).all())
      throw InputError("random_free: the detections give no support extent to draw from");
    Rng rng(options_.seed);
    PoseBatch poses;
    poses.poses.resize(options_.hypotheses, 3);
    for (int k = 0; k < options_.hypotheses; ++k) {
      const double px = rng.uniform(lo.x(), hi.x());
      const double py = rng.uniform(lo.y(), hi.y());
      const double a = rng.uniform(-std::numbers::pi, std::numbers::pi);
      poses.poses.row(k) << px, py, a;
    }
    Placement placement;
    placement.candidates = placement::candidates_in_draw_order(poses, costs);
    placement::finish_placement(placement, bare, options_.validation, options_.keep, /*exact_check=*/true);
    return placement;
  }

 private:
  RandomFreeOptions options_;
};

}  // namespace gopla::plugins::random_free

GOPLA_PLUGIN_LIBRARY(registrar) {
  registrar.add<gopla::plugins::random_free::RandomFreePlanner>();
}
