#include "gopla/geometry/plan_check.hpp"

#include <cmath>
#include <numbers>

namespace gopla::geometry {

double angle_between_deg(double a_radians, double b_radians) {
  double d = std::remainder(a_radians - b_radians, 2 * std::numbers::pi);
  return std::abs(d) * 180 / std::numbers::pi;
}

bool inside_convex_hull(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& p,
                        double tolerance) {
  if (hull.empty()) return false;
  if (hull.size() == 1) return (hull[0] - p).norm() <= tolerance;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d& b = hull[(i + 1) % hull.size()];
    const Eigen::Vector2d edge = b - a;
    const double length = edge.norm();
    if (length == 0) continue;
    // Signed distance of p to the edge's line, positive on the inner (left) side.
    const double side = (edge.x() * (p.y() - a.y()) - edge.y() * (p.x() - a.x())) / length;
    if (side < -tolerance) return false;
  }
  return true;
}

PlanCheck check_plan(const Footprint& anchor, const Footprint& object, const Plan& plan,
                     const PlanCheckOptions& options) {
  PlanCheck check;
  check.plan = plan;
  check.gap = polygon_distance(anchor.hull, object.hull);
  if (plan.relation == Relation::On) {
    if (!inside_convex_hull(anchor.hull, object.center, 1e-6)) {
      check.why = "not_over_anchor";
    } else if (std::abs(object.min_z - anchor.max_z) > options.on_tolerance) {
      check.why = "not_on_top";
    }
    check.holds = check.why.empty();
    return check;
  }
  const Eigen::Vector2d d = object.center - anchor.center;
  const double angle = std::atan2(d.y(), d.x());
  check.angle_error_deg = angle_between_deg(angle, *relation_angle(plan.relation));
  // A hair of slack so that an object exactly on the sector's edge counts as inside.
  if (d.norm() == 0 || check.angle_error_deg > options.half_width_deg + 1e-9) {
    check.why = "direction";
  } else if (check.gap > options.max_gap + 1e-9) {
    check.why = "gap";
  }
  check.holds = check.why.empty();
  return check;
}

}  // namespace gopla::geometry
