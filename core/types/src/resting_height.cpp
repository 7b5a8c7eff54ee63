#include "gopla/types/resting_height.hpp"

#include <cmath>

namespace gopla {

bool footprint_contains(const Detection& d, double x, double y, double margin) {
  const double c = std::cos(d.yaw), s = std::sin(d.yaw);
  const double dx = x - d.center.x(), dy = y - d.center.y();
  const double u = c * dx + s * dy, v = -s * dx + c * dy;  // in the footprint's own axes
  return std::abs(u) <= d.size.x() / 2 + margin && std::abs(v) <= d.size.y() / 2 + margin;
}

const Detection* on_anchor_at(const Detections& detections, const Plans* plans, double x, double y,
                              double margin) {
  if (plans == nullptr) return nullptr;
  for (const Plan& plan : plans->items) {
    if (plan.relation != Relation::On) continue;
    const Detection* anchor = detections.find(plan.anchor_id);
    if (anchor != nullptr && footprint_contains(*anchor, x, y, margin)) return anchor;
  }
  return nullptr;
}

Eigen::VectorXd resting_heights(const PoseBatch& poses, const Detections& detections, const Plans* plans) {
  Eigen::VectorXd z = Eigen::VectorXd::Zero(poses.size());
  for (Eigen::Index i = 0; i < poses.size(); ++i) {
    if (const Detection* a = on_anchor_at(detections, plans, poses.poses(i, 0), poses.poses(i, 1))) {
      z(i) = a->center.z() + a->size.z() / 2;  // the anchor's top
    }
  }
  return z;
}

}  // namespace gopla
