// Planner `sampling`: the offline low level. Pose hypotheses (x, y, yaw) are
// drawn from the coarse affordance map, scored by the weighted cost terms, the
// best of them refined by NLopt on the same costs, all ranked by total cost;
// the first candidate that passes the exact collision check is returned
// (with `exact_check: false`, the best-ranked one, unchecked).
//
//   - id: plan
//     kind: planner
//     plugin: sampling
//     params: { hypotheses: 80, refine: 16, optimizer: lbfgs }
//     costs:
//       - { plugin: affordance, weight: 500 }
//       - { plugin: tsdf_collision, weight: 1000 }
#include <algorithm>
#include <numeric>
#include <vector>

#include "gopla/kernel/param_binding.hpp"
#include "gopla/kernel/plugin.hpp"
#include "gopla/placement/affordance_maps.hpp"
#include "gopla/placement/hypotheses.hpp"
#include "gopla/placement/planner_support.hpp"
#include "gopla/stages/planner.hpp"

namespace gopla::plugins::sampling {

// The planner's parameters, each declared once (gopla/kernel/param_binding.hpp).
struct SamplingPlannerOptions {
  placement::DrawingParams drawing;
  int refine = 0;
  placement::RefineOptions refinement;
  int rounds = 0;
  double relaxed_radius = 0;
  double bounds_margin = 0;
};

const ParamBindings<SamplingPlannerOptions>& sampling_planner_params() {
  using O = SamplingPlannerOptions;
  static const auto bindings =
      ParamBindings<O>()
          .include(&O::drawing, placement::drawing_params())
          .bind(&O::refine, ParamSpec::integer("refine").def(16).range(0, 100000).describe(
                                "best hypotheses refined by NLopt"))
          .include(&O::refinement, placement::refinement_params())
          .bind_with<bool>(placement::satisfying_search_spec(),
                           [](O& o, bool v) { o.drawing.check.satisfying_search = v; })
          .bind(&O::rounds, ParamSpec::integer("rounds").def(4).range(1, 10).describe(
                                "sampling rounds while nothing passes the exact check (or, preferring plans "
                                "that hold, the chosen pose misses one): coarse map, fine map, relaxed maps"))
          .bind(&O::relaxed_radius, ParamSpec::real("relaxed_radius")
                                        .def(0.4)
                                        .range(0.01, 5.0)
                                        .describe("R of the relaxed map of rounds 3 and later (m)"))
          .bind(&O::bounds_margin, ParamSpec::real("bounds_margin")
                                       .def(0.05)
                                       .range(0.0, 2.0)
                                       .describe("poses kept within the support's extent grown by this (m)"));
  return bindings;
}

class SamplingPlanner final : public Planner {
 public:
  explicit SamplingPlanner(const StageConfig& config)
      : Planner(config), options_(sampling_planner_params().read(config.params)) {}

  static PluginDescriptor describe() {
    return sampling_planner_params().declare(describe_kind(
        "sampling", "1.0.0",
        "hypotheses from the coarse map, NLopt refinement on the cost terms, exact validation"));
  }

  Placement plan(const PlannerInputs& in, CostSet& costs, RunContext& ctx) override {
    if (in.affordance == nullptr || in.affordance->size() == 0)
      throw InputError("sampling: no affordance map");
    if (auto early = placement::infeasible_before_search(in)) return *early;
    const AffordanceField& field = *in.affordance;
    // Round 0 draws from the coarse map (the paper). When none of its
    // candidates survives the exact check (the obvious spot is taken), round 1
    // draws from the fine map, wider and flatter, and the last rounds from a
    // relaxed map: the label shape around the coarse centres with
    // `relaxed_radius` instead of R, as close to the wanted spot as there is
    // room. Candidates of every round compete; hypotheses are centred on
    // visible resting surface only (not on top of other objects).
    const placement::DrawingParams& drawing = options_.drawing;
    Placement placement;
    PoseBatch pool;
    pool.poses.resize(0, 3);
    for (int round = 0; round < options_.rounds; ++round) {
      const bool coarse = round == 0 && field.coarse.size() == field.size();
      const bool relaxed = round >= 2 && field.centers.cols() > 0;
      const Eigen::VectorXd activation = placement::on_resting_surface(field,
                                                                       relaxed  ? relaxed_map(field, round)
                                                                       : coarse ? field.coarse
                                                                                : field.composed,
                                                                       in.detections, in.plans);
      placement::HypothesisOptions options = drawing.hypotheses;
      options.seed = drawing.hypotheses.seed + 7919ULL * static_cast<std::uint64_t>(round);
      options.jitter = drawing.hypotheses.jitter * std::min(1 << (2 * round), 16);  // 1, 4, 16, 16 x
      options.sharpness = drawing.hypotheses.sharpness / (1 << round);              // flatter
      PoseBatch drawn = placement::draw_hypotheses(field, activation, options, nullptr);
      placement::refine_best(drawn, costs, in, options_.refine, options_.refinement, options_.bounds_margin);
      ctx.check();
      placement = Placement();
      placement.candidates = placement::pool_and_rank(pool, drawn, costs);
      placement::finish_placement(placement, in, drawing.check.validation, drawing.check.keep,
                                  drawing.check.exact_check);
      if (!placement::another_round_may_help(placement, drawing.check)) break;
    }
    placement::search_where_plans_hold(placement, pool, in, costs, drawing.check);
    return placement;
  }

 private:
  // The label shape around the coarse centres, `relaxed_radius` wide (growing by half per extra round).
  [[nodiscard]] Eigen::VectorXd relaxed_map(const AffordanceField& field, int round) const {
    const double radius = options_.relaxed_radius * (1.0 + 0.5 * (round - 2));
    Eigen::VectorXd out(field.size());
    for (Eigen::Index i = 0; i < field.size(); ++i) {
      const double d = (field.centers.colwise() - field.points.col(i)).colwise().norm().minCoeff();
      out(i) = affordance_label(d, radius);
    }
    return out;
  }

  SamplingPlannerOptions options_;
};

}  // namespace gopla::plugins::sampling

GOPLA_PLUGIN_LIBRARY(registrar) {
  registrar.add<gopla::plugins::sampling::SamplingPlanner>();
}
