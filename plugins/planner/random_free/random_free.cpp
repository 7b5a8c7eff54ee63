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
#include "gopla/kernel/plugin.hpp"
#include "gopla/plugins/planner_support.hpp"
#include "gopla/stages/planner.hpp"

namespace gopla::plugins {

class RandomFreePlanner final : public Planner {
 public:
  explicit RandomFreePlanner(const StageConfig& config)
      : Planner(config),
        hypotheses_(config.params.get<int>("hypotheses")),
        keep_(config.params.get<int>("keep")),
        seed_(static_cast<std::uint64_t>(config.params.get<int>("seed"))) {
    validation_.tolerance = config.params.get<double>("tolerance");
    validation_.max_checked = config.params.get<int>("max_checked");
  }

  static PluginDescriptor describe() {
    return describe_kind("random_free", "1.0.0",
                         "baseline: a random collision-free pose on the support, no semantics (plans and "
                         "affordance map ignored)")
        .param(ParamSpec::integer("hypotheses")
                   .def(200)
                   .range(1, 100000)
                   .describe("poses drawn uniformly over the support's extent"))
        .param(ParamSpec::real("tolerance")
                   .def(0.01)
                   .range(0.0, 0.1)
                   .describe("exact check: object points this close to the scene collide (m)"))
        .param(ParamSpec::integer("max_checked")
                   .def(1000)
                   .range(1, 100000)
                   .describe("candidates checked exactly, in draw order"))
        .param(ParamSpec::integer("keep").def(10).range(1, 100000).describe("candidates reported"))
        .param(ParamSpec::integer("seed").def(0).range(0, 1 << 30).describe("seed of the draw"));
  }

  Placement plan(const PlannerInputs& in, CostSet& costs, RunContext& /*ctx*/) override {
    // No semantics: neither the plans nor the map reach the search or the check.
    const PlannerInputs bare{in.request, in.detections, nullptr, nullptr};
    if (auto early = infeasible_before_search(bare)) return *early;
    const Eigen::Vector2d lo = in.detections.support_min, hi = in.detections.support_max;
    if (!((hi - lo).array() > 0).all())
      throw InputError("random_free: the detections give no support extent to draw from");
    std::mt19937_64 rng(seed_);
    std::uniform_real_distribution<double> x(lo.x(), hi.x()), y(lo.y(), hi.y());
    std::uniform_real_distribution<double> yaw(-std::numbers::pi, std::numbers::pi);
    PoseBatch poses;
    poses.poses.resize(hypotheses_, 3);
    for (int k = 0; k < hypotheses_; ++k) {
      const double px = x(rng);
      const double py = y(rng);
      const double a = yaw(rng);
      poses.poses.row(k) << px, py, a;
    }
    Placement placement;
    placement.candidates = candidates_in_draw_order(poses, costs);
    finish_placement(placement, bare, validation_, keep_, /*exact_check=*/true);
    return placement;
  }

 private:
  int hypotheses_, keep_;
  std::uint64_t seed_;
  ValidationOptions validation_;
};

}  // namespace gopla::plugins

GOPLA_PLUGIN_LIBRARY(registrar) {
  registrar.add<gopla::plugins::RandomFreePlanner>();
}
