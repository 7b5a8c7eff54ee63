#include "gopla/placement/satisfying_search.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "gopla/kernel/error.hpp"
#include "gopla/placement/planner_support.hpp"
#include "gopla/types/resting_height.hpp"

namespace gopla::placement {

namespace {

void check_options(const SatisfyingSearchOptions& options) {
  if (!(options.step > 0) || options.orientations < 1 || options.max_poses < 1)
    throw InputError("satisfying_poses: step, orientations and max_poses must be positive");
}

PoseBatch empty_batch() {
  PoseBatch out;
  out.poses.resize(0, 3);
  return out;
}

// Poses on a grid over `region`, centred in it (the same margin on both
// sides), `orientations` yaws each from `yaw_hint`.
PoseBatch grid_over(const Eigen::AlignedBox2d& region, double yaw_hint,
                    const SatisfyingSearchOptions& options) {
  // A room-sized region at 2 cm would be millions of poses: coarser there.
  const Eigen::Vector2d extent = region.sizes();
  const double step = std::max(options.step, std::sqrt(extent.x() * extent.y() / 40000.0));
  const int nx = static_cast<int>(std::floor(extent.x() / step)) + 1;
  const int ny = static_cast<int>(std::floor(extent.y() / step)) + 1;
  const double yaw0 = std::isfinite(yaw_hint) ? yaw_hint : 0.0;
  PoseBatch grid;
  grid.poses.resize(static_cast<Eigen::Index>(nx) * ny * options.orientations, 3);
  const Eigen::Vector2d first = region.min() + 0.5 * (extent - step * Eigen::Vector2d(nx - 1, ny - 1));
  Eigen::Index n = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      for (int k = 0; k < options.orientations; ++k)
        grid.poses.row(n++) << first.x() + i * step, first.y() + j * step,
            std::remainder(yaw0 + 2 * M_PI * k / options.orientations, 2 * M_PI);
  return grid;
}

// The rows of `poses` at `rows`, in that order.
PoseBatch rows_of(const PoseBatch& poses, const std::vector<Eigen::Index>& rows) {
  PoseBatch out;
  out.poses.resize(static_cast<Eigen::Index>(rows.size()), 3);
  for (std::size_t r = 0; r < rows.size(); ++r)
    out.poses.row(static_cast<Eigen::Index>(r)) = poses.poses.row(rows[r]);
  return out;
}

// The `max_poses` of `poses` with the lowest total cost, best first (the
// given order without cost terms).
PoseBatch lowest_cost(const PoseBatch& poses, CostSet& costs, int max_poses) {
  std::vector<Eigen::Index> order(static_cast<std::size_t>(poses.size()));
  std::iota(order.begin(), order.end(), 0);
  if (!costs.empty() && poses.size() > 0) {
    Eigen::ArrayXd total;
    costs.evaluate(poses, total);
    order = cost_order(total);
  }
  order.resize(std::min<std::size_t>(order.size(), static_cast<std::size_t>(max_poses)));
  return rows_of(poses, order);
}

std::optional<Eigen::AlignedBox2d> support_extent(const Detections& detections) {
  const Eigen::Vector2d lo = detections.support_min, hi = detections.support_max;
  if (!((hi - lo).array() > 0).all()) return std::nullopt;
  return Eigen::AlignedBox2d(lo, hi);
}

}  // namespace

PoseBatch satisfying_poses(const PlanJudge& judge, const PlannerInputs& in, double yaw_hint, CostSet& costs,
                           const SatisfyingSearchOptions& options) {
  check_options(options);
  std::optional<Eigen::AlignedBox2d> region = judge.reachable_region();
  if (!region) return empty_batch();
  if (const auto extent = support_extent(in.detections)) region = region->intersection(*extent);
  if (region->isEmpty()) return empty_batch();
  const PoseBatch grid = grid_over(*region, yaw_hint, options);
  const Eigen::VectorXd z = resting_heights(grid, in.detections, in.plans);
  std::vector<Eigen::Index> holding;
  for (Eigen::Index r = 0; r < grid.size(); ++r)
    if (judge.all_hold(grid.at(r), z(r))) holding.push_back(r);
  return lowest_cost(rows_of(grid, holding), costs, options.max_poses);
}

PoseBatch support_grid_poses(const PlannerInputs& in, double yaw_hint, CostSet& costs,
                             const SatisfyingSearchOptions& options) {
  check_options(options);
  const auto extent = support_extent(in.detections);
  if (!extent) return empty_batch();
  return lowest_cost(grid_over(*extent, yaw_hint, options), costs, options.max_poses);
}

}  // namespace gopla::placement
