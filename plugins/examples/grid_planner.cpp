// Example planner: ranks the best affordance points at a few yaws by the cost terms.
//
//   - id: plan
//     kind: planner
//     plugin: grid_search
//     params: { hypotheses: 80 }
//     costs:
//       - { plugin: affordance, weight: 500 }
//       - { plugin: footprint_overlap, weight: 1000 }
#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "example_plugins.hpp"
#include "gopla/kernel/param_binding.hpp"

namespace gopla::plugins::examples {

namespace {
// Each parameter declared once: describe() shows it, the constructor reads it.
const ParamBindings<GridSearchPlanner::Options>& grid_search_params() {
  using O = GridSearchPlanner::Options;
  static const auto bindings =
      ParamBindings<O>()
          .bind(&O::hypotheses, ParamSpec::integer("hypotheses")
                                    .def(80)
                                    .range(1, 100000)
                                    .describe("grid points taken, best first"))
          .bind(&O::yaws, ParamSpec::integer("yaws").def(4).range(1, 72).describe(
                              "yaw angles tried per point, over 180 degrees"))
          .bind(&O::keep, ParamSpec::integer("keep").def(5).range(1, 1000).describe("candidates reported"));
  return bindings;
}
}  // namespace

// A planner passes its config on: that is how it receives its cost terms.
GridSearchPlanner::GridSearchPlanner(const StageConfig& config)
    : Planner(config), options_(grid_search_params().read(config.params)) {}

PluginDescriptor GridSearchPlanner::describe() {
  return grid_search_params().declare(
      describe_kind("grid_search", "1.0.0", "cost terms evaluated on the best affordance points (example)"));
}

Placement GridSearchPlanner::plan(const PlannerInputs& in, CostSet& costs, RunContext& ctx) {
  if (in.affordance == nullptr || in.affordance->size() == 0)
    throw InputError("no affordance map to plan on");
  const AffordanceField& field = *in.affordance;
  std::vector<Eigen::Index> order(static_cast<std::size_t>(field.size()));
  std::iota(order.begin(), order.end(), 0);
  const auto take = std::min<std::size_t>(order.size(), static_cast<std::size_t>(options_.hypotheses));
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(take), order.end(),
                    [&](Eigen::Index a, Eigen::Index b) { return field.composed(a) > field.composed(b); });

  PoseBatch batch;
  const int yaws = options_.yaws;
  batch.poses.resize(static_cast<Eigen::Index>(take) * yaws, 3);
  for (std::size_t k = 0; k < take; ++k) {
    for (int y = 0; y < yaws; ++y) {
      const Eigen::Index row = static_cast<Eigen::Index>(k) * yaws + y;
      batch.poses(row, 0) = field.points(0, order[k]);
      batch.poses(row, 1) = field.points(1, order[k]);
      batch.poses(row, 2) = std::numbers::pi * y / yaws;
    }
  }
  ctx.check();
  Eigen::ArrayXd total;
  costs.evaluate(batch, total);
  std::vector<Eigen::Index> ranked(static_cast<std::size_t>(batch.size()));
  std::iota(ranked.begin(), ranked.end(), 0);
  std::stable_sort(ranked.begin(), ranked.end(),
                   [&](Eigen::Index a, Eigen::Index b) { return total(a) < total(b); });

  Placement placement;
  for (std::size_t k = 0; k < ranked.size() && static_cast<int>(k) < options_.keep; ++k) {
    placement.candidates.push_back({batch.at(ranked[k]), total(ranked[k]), costs.breakdown(ranked[k])});
  }
  placement.feasible = !placement.candidates.empty() && std::isfinite(placement.candidates.front().cost);
  if (placement.feasible) {
    // The example knows no camera and no object model: the pose is reported in
    // the support frame only, for an object whose file frame is its model frame.
    // A real planner passes the scene's T_camera_support and the model's
    // T_model_file (ObjectModel), so that T_CO is the pose of the user's mesh file.
    placement.chosen = make_chosen_pose(placement.candidates.front().pose, /*z=*/0, /*candidate=*/0,
                                        Eigen::Matrix4d::Identity(), Eigen::Isometry3d::Identity());
  } else {
    placement.reason = "no_free_space";
    placement.note = "no finite-cost candidate";
  }
  return placement;
}

}  // namespace gopla::plugins::examples
