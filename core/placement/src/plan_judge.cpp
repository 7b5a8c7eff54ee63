#include "gopla/placement/plan_judge.hpp"

#include <cmath>
#include <set>

namespace gopla::placement {

PlanJudge::PlanJudge(const Detections& detections, const Plans* plans, const ObjectModel& object,
                     const geometry::PlanCheckOptions& options)
    : options_(options) {
  if (plans == nullptr || plans->items.empty() || detections.scene == nullptr ||
      !detections.scene->support.valid() || object.mesh.vertices.cols() == 0)
    return;
  std::set<int> ids;
  for (const Plan& plan : plans->items) ids.insert(plan.anchor_id);
  for (auto& f : geometry::instance_footprints(*detections.scene, 0.02, ids))
    anchors_.emplace(f.id, std::move(f.footprint));
  for (const Plan& plan : plans->items)
    if (anchors_.count(plan.anchor_id) > 0) plans_.push_back(plan);
  if (plans_.empty()) {
    anchors_.clear();
    return;
  }
  const geometry::Footprint own = geometry::footprint_of(object.mesh.vertices.cast<double>());
  const auto n = static_cast<Eigen::Index>(own.hull.size());
  outline_.resize(3, 2 * n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector2d& p = own.hull[static_cast<std::size_t>(i)];
    outline_.col(i) << p.x(), p.y(), own.min_z;
    outline_.col(n + i) << p.x(), p.y(), own.max_z;
  }
}

std::optional<geometry::Footprint> PlanJudge::object_footprint(const Pose2& pose, double z) const {
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.yaw) || !std::isfinite(z))
    return std::nullopt;
  return geometry::footprint_of(support_T_object(pose, z) * outline_);
}

std::vector<geometry::PlanCheck> PlanJudge::failed(const Pose2& pose, double z) const {
  std::vector<geometry::PlanCheck> out;
  if (!active()) return out;
  const std::optional<geometry::Footprint> footprint = object_footprint(pose, z);
  if (!footprint) {
    for (const Plan& plan : plans_) out.push_back({plan, false, 0, 0, "direction"});
    return out;
  }
  const geometry::Footprint& object = *footprint;
  for (const Plan& plan : plans_) {
    geometry::PlanCheck check = geometry::check_plan(anchors_.at(plan.anchor_id), object, plan, options_);
    if (!check.holds) out.push_back(std::move(check));
  }
  return out;
}

bool PlanJudge::all_hold_with_margin(const Pose2& pose, double z, double gap, double angle_deg) const {
  if (!active()) return true;
  const std::optional<geometry::Footprint> object = object_footprint(pose, z);
  if (!object) return false;
  for (const Plan& plan : plans_) {
    const geometry::PlanCheck check =
        geometry::check_plan(anchors_.at(plan.anchor_id), *object, plan, options_);
    if (!check.holds) return false;
    if (plan.relation == Relation::On) continue;
    if (check.gap > options_.max_gap - gap || check.angle_error_deg > options_.half_width_deg - angle_deg)
      return false;
  }
  return true;
}

std::optional<Eigen::AlignedBox2d> PlanJudge::reachable_region() const {
  if (!active()) return std::nullopt;
  const double reach = outline_.topRows<2>().colwise().norm().maxCoeff();
  Eigen::AlignedBox2d region;
  bool first = true;
  for (const Plan& plan : plans_) {
    const geometry::Footprint& anchor = anchors_.at(plan.anchor_id);
    const double grow = plan.relation == Relation::On ? 0.0 : options_.max_gap + reach;
    const Eigen::AlignedBox2d box(anchor.lower.array() - grow, anchor.upper.array() + grow);
    region = first ? box : region.intersection(box);
    first = false;
  }
  if (region.isEmpty()) return std::nullopt;
  return region;
}

}  // namespace gopla::placement
