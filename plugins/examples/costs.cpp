// Example cost terms.
#include <algorithm>
#include <cmath>
#include <vector>

#include "example_plugins.hpp"
#include "gopla/kernel/param_binding.hpp"
#include "tabletop.hpp"

namespace gopla::plugins::examples {

namespace {
// Each parameter declared once: describe() shows it, the constructor reads it.
const ParamBindings<AffordanceCost::Options>& affordance_at_pose_params() {
  using O = AffordanceCost::Options;
  static const auto bindings = ParamBindings<O>().bind(
      &O::neighbours, ParamSpec::integer("neighbours").def(4).range(1, 64).describe("points interpolated"));
  return bindings;
}

const ParamBindings<FootprintOverlapCost::Options>& footprint_overlap_params() {
  using O = FootprintOverlapCost::Options;
  static const auto bindings =
      ParamBindings<O>()
          .bind(&O::margin, ParamSpec::real("margin").def(0.01).range(0.0, 0.5).describe(
                                "clearance added around the object (m)"))
          .bind(&O::stay_on_support, ParamSpec::boolean("stay_on_support")
                                         .def(true)
                                         .describe("count area off the support surface too"));
  return bindings;
}
}  // namespace

AffordanceCost::AffordanceCost(const StageConfig& config)
    : options_(affordance_at_pose_params().read(config.params)) {}

PluginDescriptor AffordanceCost::describe() {
  return affordance_at_pose_params().declare(
      describe_kind("affordance_at_pose", "1.0.0", "1 - affordance at the pose (example)"));
}

void AffordanceCost::prepare(const PlannerInputs& in, RunContext& /*ctx*/) {
  if (in.affordance == nullptr) throw InputError("the affordance cost needs an affordance map");
  field_ = in.affordance;
}

double AffordanceCost::affordance_at(double x, double y) const {
  // Inverse-distance weighting over the nearest points (a linear scan: the
  // example grids are small; the real cost term uses a k-d tree).
  const Eigen::Index n = field_->size();
  if (n == 0) return 0;
  const auto k = static_cast<std::size_t>(std::min<Eigen::Index>(options_.neighbours, n));
  std::vector<std::pair<double, Eigen::Index>> nearest;
  nearest.reserve(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    const double dx = field_->points(0, i) - x;
    const double dy = field_->points(1, i) - y;
    nearest.emplace_back(dx * dx + dy * dy, i);
  }
  std::partial_sort(nearest.begin(), nearest.begin() + static_cast<std::ptrdiff_t>(k), nearest.end());
  double sum = 0, weights = 0;
  for (std::size_t j = 0; j < k; ++j) {
    const double w = 1.0 / (std::sqrt(nearest[j].first) + 1e-6);
    sum += w * field_->composed(nearest[j].second);
    weights += w;
  }
  return sum / weights;
}

void AffordanceCost::evaluate(const CostBatch& batch, CostOutput& out) {
  constexpr double h = 1e-3;  // central differences: the interpolation has no closed-form gradient
  const PoseBatch& poses = batch.poses;
  for (Eigen::Index i = 0; i < poses.size(); ++i) {
    const double x = poses.poses(i, 0);
    const double y = poses.poses(i, 1);
    out.cost(i) = 1.0 - affordance_at(x, y);
    if (out.gradient != nullptr) {
      (*out.gradient)(i, 0) = -(affordance_at(x + h, y) - affordance_at(x - h, y)) / (2 * h);
      (*out.gradient)(i, 1) = -(affordance_at(x, y + h) - affordance_at(x, y - h)) / (2 * h);
    }
  }
}

FootprintOverlapCost::FootprintOverlapCost(const StageConfig& config)
    : options_(footprint_overlap_params().read(config.params)) {}

PluginDescriptor FootprintOverlapCost::describe() {
  return footprint_overlap_params().declare(
      describe_kind("footprint_overlap", "1.0.0",
                    "fraction of the footprint over other objects or off the support (example)"));
}

void FootprintOverlapCost::prepare(const PlannerInputs& in, RunContext& /*ctx*/) {
  detections_ = &in.detections;
  object_size_ = object_size(in.request);
}

double FootprintOverlapCost::cost_at(double x, double y, double yaw) const {
  const Eigen::Vector2d size = object_size_.head<2>() + Eigen::Vector2d::Constant(2 * options_.margin);
  const auto object = footprint_corners({x, y}, size, yaw);
  double area = 0;
  for (const auto& d : detections_->items) {
    area += overlap_area(object, footprint_corners(d.center.head<2>(), d.size.head<2>(), d.yaw));
  }
  if (options_.stay_on_support) {
    const Eigen::Vector2d lo = detections_->support_min;
    const Eigen::Vector2d hi = detections_->support_max;
    const auto support = footprint_corners((lo + hi) / 2, hi - lo, 0.0);
    area += std::max(0.0, size.x() * size.y() - overlap_area(object, support));
  }
  // A fraction of the object's own footprint, so that the weight is comparable
  // with the affordance cost (both in [0, 1] per pose, this one up to a few).
  return area / (size.x() * size.y());
}

void FootprintOverlapCost::evaluate(const CostBatch& batch, CostOutput& out) {
  constexpr double h = 1e-3;
  const PoseBatch& poses = batch.poses;
  for (Eigen::Index i = 0; i < poses.size(); ++i) {
    const Pose2 p = poses.at(i);
    out.cost(i) = cost_at(p.x, p.y, p.yaw);
    if (out.gradient != nullptr) {
      (*out.gradient)(i, 0) = (cost_at(p.x + h, p.y, p.yaw) - cost_at(p.x - h, p.y, p.yaw)) / (2 * h);
      (*out.gradient)(i, 1) = (cost_at(p.x, p.y + h, p.yaw) - cost_at(p.x, p.y - h, p.yaw)) / (2 * h);
      (*out.gradient)(i, 2) = (cost_at(p.x, p.y, p.yaw + h) - cost_at(p.x, p.y, p.yaw - h)) / (2 * h);
    }
  }
}

}  // namespace gopla::plugins::examples
