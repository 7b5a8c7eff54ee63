#include "free_side.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gopla::plugins::rule_based {

namespace {

bool contains(const Detection& d, const Eigen::Vector2d& p) {
  const Eigen::Vector2d q = p - d.center.head<2>();
  const double c = std::cos(d.yaw), s = std::sin(d.yaw);
  const double u = c * q.x() + s * q.y(), v = -s * q.x() + c * q.y();
  return std::abs(u) <= d.size.x() / 2 && std::abs(v) <= d.size.y() / 2;
}

// Interval of the footprint's projection on a unit axis.
std::pair<double, double> project(const Detection& d, const Eigen::Vector2d& axis) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& c : footprint_corners(d)) {
    const double x = c.dot(axis);
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  return {lo, hi};
}

}  // namespace

std::array<Eigen::Vector2d, 4> footprint_corners(const Detection& d) {
  const Eigen::Vector2d c = d.center.head<2>();
  const Eigen::Vector2d u(std::cos(d.yaw), std::sin(d.yaw)), v(-std::sin(d.yaw), std::cos(d.yaw));
  const Eigen::Vector2d hu = u * d.size.x() / 2, hv = v * d.size.y() / 2;
  return {c + hu + hv, c + hu - hv, c - hu - hv, c - hu + hv};
}

std::array<SideRoom, 4> side_rooms(const Detections& detections, const Detection& anchor,
                                   const Eigen::Vector2d& object_size) {
  const std::array<std::pair<Relation, Eigen::Vector2d>, 4> sides{
      std::pair{Relation::Left, Eigen::Vector2d(-1, 0)}, std::pair{Relation::Right, Eigen::Vector2d(1, 0)},
      std::pair{Relation::Front, Eigen::Vector2d(0, -1)}, std::pair{Relation::Behind, Eigen::Vector2d(0, 1)}};
  const double half_width = std::max(object_size.minCoeff(), 0.0) / 2;
  const bool support_known = (detections.support_max - detections.support_min).minCoeff() > 0;
  const Eigen::Vector2d centre = anchor.center.head<2>();
  std::array<SideRoom, 4> out{};
  for (std::size_t s = 0; s < sides.size(); ++s) {
    const auto& [side, dir] = sides[s];
    const Eigen::Vector2d across(-dir.y(), dir.x());
    const auto [a_lo, a_hi] = project(anchor, dir);
    const auto [a_lo_x, a_hi_x] = project(anchor, across);
    // The corridor: as wide as the object, centred on the anchor's centre line.
    const double c_mid = (a_lo_x + a_hi_x) / 2;
    const double c_lo = c_mid - half_width, c_hi = c_mid + half_width;
    double room = kRoomCap;
    for (const auto& other : detections.items) {
      if (other.id == anchor.id) continue;
      if (contains(other, centre) || contains(anchor, other.center.head<2>())) continue;  // stacked
      const auto [o_lo, o_hi] = project(other, dir);
      const auto [x_lo, x_hi] = project(other, across);
      if (x_hi <= c_lo || x_lo >= c_hi || o_hi <= a_hi)
        continue;  // outside the corridor, or not beyond the anchor
      room = std::min(room, std::max(0.0, o_lo - a_hi));
    }
    if (support_known) {
      // Distance from the anchor's edge to the support's edge along `dir`.
      double edge = 0;
      if (dir.x() > 0) edge = detections.support_max.x();
      if (dir.x() < 0) edge = -detections.support_min.x();
      if (dir.y() > 0) edge = detections.support_max.y();
      if (dir.y() < 0) edge = -detections.support_min.y();
      room = std::min(room, std::max(0.0, edge - a_hi));
    }
    out[s] = {side, room};
  }
  return out;
}

SideRoom best_side(const std::array<SideRoom, 4>& rooms, const std::vector<Relation>& preference) {
  auto rank = [&](Relation r) {
    const auto it = std::find(preference.begin(), preference.end(), r);
    return it == preference.end() ? preference.size() : static_cast<std::size_t>(it - preference.begin());
  };
  SideRoom best = rooms.front();
  bool first = true;
  for (const auto& r : rooms) {
    if (first || r.room > best.room + kRoomTolerance ||
        (std::abs(r.room - best.room) <= kRoomTolerance && rank(r.side) < rank(best.side))) {
      best = r;
      first = false;
    }
  }
  return best;
}

}  // namespace gopla::plugins::rule_based
