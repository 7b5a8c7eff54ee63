// Planner `affordance_sampler`: poses drawn straight from the coarse
// affordance map and ranked by the map's activation where they were drawn, no
// optimisation (the paper's ablation V3: no planner). Cost terms, when
// configured, are evaluated for the report only. The first candidate that
// passes the exact collision check is returned (with `exact_check: false`,
// the first candidate, unchecked, as in the paper's ablation).
//
//   - id: plan
//     kind: planner
//     plugin: affordance_sampler
//     params: { hypotheses: 80 }
#include <algorithm>
#include <numeric>
#include <vector>

#include "gopla/kernel/param_binding.hpp"
#include "gopla/kernel/plugin.hpp"
#include "gopla/placement/hypotheses.hpp"
#include "gopla/placement/planner_support.hpp"
#include "gopla/stages/planner.hpp"

namespace gopla::plugins::affordance_sampler {

class AffordanceSamplerPlanner final : public Planner {
 public:
  // Its parameters are the shared drawing group's, nothing of its own.
  explicit AffordanceSamplerPlanner(const StageConfig& config)
      : Planner(config), drawing_(placement::drawing_params().read(config.params)) {}

  static PluginDescriptor describe() {
    return placement::drawing_params().declare(
        describe_kind("affordance_sampler", "1.0.0",
                      "poses drawn from the coarse map, ranked by it, no optimisation (ablation V3)"));
  }

  Placement plan(const PlannerInputs& in, CostSet& costs, RunContext& /*ctx*/) override {
    if (in.affordance == nullptr || in.affordance->size() == 0) {
      throw InputError("affordance_sampler: no affordance map");
    }
    if (auto early = placement::infeasible_before_search(in)) return *early;
    const AffordanceField& field = *in.affordance;
    const Eigen::VectorXd& activation = field.coarse.size() == field.size() ? field.coarse : field.composed;
    std::vector<Eigen::Index> source;
    const PoseBatch poses = placement::draw_hypotheses(field, activation, drawing_.hypotheses, &source);
    Eigen::ArrayXd report_costs;
    costs.evaluate(poses, report_costs);  // zeros without cost terms
    std::vector<Eigen::Index> order(static_cast<std::size_t>(poses.size()));
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) {
      return activation(source[static_cast<std::size_t>(a)]) >
             activation(source[static_cast<std::size_t>(b)]);
    });
    Placement placement;
    for (const Eigen::Index i : order)
      placement.candidates.push_back({poses.at(i), report_costs(i), costs.breakdown(i)});
    placement::finish_placement(placement, in, drawing_.check.validation, drawing_.check.keep,
                                drawing_.check.exact_check);
    return placement;
  }

 private:
  placement::DrawingParams drawing_;
};

}  // namespace gopla::plugins::affordance_sampler

GOPLA_PLUGIN_LIBRARY(registrar) {
  registrar.add<gopla::plugins::affordance_sampler::AffordanceSamplerPlanner>();
}
