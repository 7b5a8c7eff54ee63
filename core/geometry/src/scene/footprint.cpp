// Footprints: 2D convex hulls on the support plane, their distance, and the
// relation of one to another. Andrew's monotone chain after an Akl–Toussaint
// filter rather than PCL's ConvexHull (qhull): exact, no PCL cloud copy, no
// qhull failure on collinear or tiny inputs, and faster (measured on 27k points
// of two mOSD objects: 0.7 ms against qhull's 1.6 ms; the chain alone took 6 ms).
#include "gopla/geometry/footprint.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>

#include "gopla/geometry/support.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::geometry {
namespace {

using Vec2 = Eigen::Vector2d;

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

bool on_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}

bool segments_intersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  return (d1 == 0 && on_segment(a, c, d)) || (d2 == 0 && on_segment(b, c, d)) ||
         (d3 == 0 && on_segment(c, a, b)) || (d4 == 0 && on_segment(d, a, b));
}

double segment_distance(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  if (segments_intersect(a, b, c, d)) return 0;
  return std::min({point_segment_distance(a, c, d), point_segment_distance(b, c, d),
                   point_segment_distance(c, a, b), point_segment_distance(d, a, b)});
}

// Inside or on the boundary of a counter-clockwise convex polygon of >= 3 vertices.
bool inside_convex(const Vec2& p, const std::vector<Vec2>& polygon) {
  if (polygon.size() < 3) return false;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    if (cross(polygon[i], polygon[(i + 1) % polygon.size()], p) < 0) return false;
  }
  return true;
}

// Akl–Toussaint: points strictly inside the polygon of the extremes in eight
// directions cannot be hull vertices; dropping them first leaves a few percent
// of an object's points to sort.
void drop_interior(std::vector<Vec2>& points) {
  if (points.size() < 64) return;
  std::array<std::size_t, 8> extreme{};  // counter-clockwise: -x, -(x+y), -y, x-y, +x, x+y, +y, y-x
  auto score = [](const Vec2& p, int k) {
    switch (k) {
      case 0:
        return -p.x();
      case 1:
        return -(p.x() + p.y());
      case 2:
        return -p.y();
      case 3:
        return p.x() - p.y();
      case 4:
        return p.x();
      case 5:
        return p.x() + p.y();
      case 6:
        return p.y();
      default:
        return p.y() - p.x();
    }
  };
  for (std::size_t i = 1; i < points.size(); ++i) {
    for (int k = 0; k < 8; ++k) {
      if (score(points[i], k) > score(points[extreme[static_cast<std::size_t>(k)]], k))
        extreme[static_cast<std::size_t>(k)] = i;
    }
  }
  std::vector<Vec2> polygon;
  for (const std::size_t e : extreme) {
    if (polygon.empty() || points[e] != polygon.back()) polygon.push_back(points[e]);
  }
  while (polygon.size() > 1 && polygon.back() == polygon.front()) polygon.pop_back();
  if (polygon.size() < 3) return;
  auto strictly_inside = [&](const Vec2& p) {
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      if (cross(polygon[i], polygon[(i + 1) % polygon.size()], p) <= 0) return false;
    }
    return true;
  };
  points.erase(std::remove_if(points.begin(), points.end(), strictly_inside), points.end());
}

}  // namespace

std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> points) {
  drop_interior(points);
  std::sort(points.begin(), points.end(),
            [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  std::vector<Vec2> hull(2 * points.size());
  std::size_t k = 0;
  for (const auto& p : points) {  // lower chain
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {  // upper chain
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);  // the last point repeats the first
  return hull;
}

Footprint footprint_of(const Eigen::Matrix3Xd& points_support) {
  if (points_support.cols() == 0) throw InputError("footprint_of: no points");
  std::vector<Vec2> xy(static_cast<std::size_t>(points_support.cols()));
  for (Eigen::Index i = 0; i < points_support.cols(); ++i)
    xy[static_cast<std::size_t>(i)] = points_support.col(i).head<2>();
  Footprint f;
  f.hull = convex_hull(std::move(xy));
  f.min_z = points_support.row(2).minCoeff();
  f.max_z = points_support.row(2).maxCoeff();
  f.lower = f.upper = f.hull.front();
  for (const auto& p : f.hull) {
    f.lower = f.lower.cwiseMin(p);
    f.upper = f.upper.cwiseMax(p);
  }
  // Shoelace area and centroid.
  double twice_area = 0;
  Vec2 weighted = Vec2::Zero();
  for (std::size_t i = 0; i < f.hull.size(); ++i) {
    const Vec2& a = f.hull[i];
    const Vec2& b = f.hull[(i + 1) % f.hull.size()];
    const double c = a.x() * b.y() - b.x() * a.y();
    twice_area += c;
    weighted += c * (a + b);
  }
  f.area = twice_area / 2;
  if (f.hull.size() >= 3 && f.area > 1e-15) {
    f.center = weighted / (3 * twice_area);
  } else {
    f.area = 0;
    f.center = Vec2::Zero();
    for (const auto& p : f.hull) f.center += p;
    f.center /= static_cast<double>(f.hull.size());
  }
  return f;
}

double polygon_distance(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  if (a.empty() || b.empty()) throw InputError("polygon_distance: an empty polygon");
  if (inside_convex(a.front(), b) || inside_convex(b.front(), a)) return 0;
  double best = std::numeric_limits<double>::infinity();
  // A point is one degenerate edge, a segment one edge, a polygon its closed boundary.
  const std::size_t ea = a.size() < 3 ? 1 : a.size(), eb = b.size() < 3 ? 1 : b.size();
  for (std::size_t i = 0; i < ea; ++i) {
    const Vec2& a0 = a[i];
    const Vec2& a1 = a[(i + 1) % a.size()];
    for (std::size_t j = 0; j < eb; ++j) {
      best = std::min(best, segment_distance(a0, a1, b[j], b[(j + 1) % b.size()]));
      if (best == 0) return 0;
    }
  }
  return best;
}

RelationMeasure relation_between(const Footprint& anchor, const Footprint& object, double on_tolerance) {
  RelationMeasure m;
  const Vec2 d = object.center - anchor.center;
  m.angle = std::atan2(d.y(), d.x());
  m.sector = relation_for_angle(m.angle);
  m.gap = polygon_distance(anchor.hull, object.hull);
  m.overlapping = m.gap == 0;
  m.relation = (m.overlapping && object.min_z >= anchor.max_z - on_tolerance) ? Relation::On : m.sector;
  return m;
}

namespace {

// The cloud's point indices of every instance but "none" and the support (or
// of those `only` names), by id.
std::map<int, std::vector<Eigen::Index>> instance_members(const Scene& scene, const std::set<int>& only) {
  const PointCloud& cloud = scene.cloud;
  std::map<int, std::vector<Eigen::Index>> members;
  if (!cloud.has_instance()) return members;
  for (Eigen::Index i = 0; i < cloud.size(); ++i) {
    const int id = cloud.instance(i);
    const bool wanted = only.empty() ? id != 0 && id != scene.support_instance : only.count(id) > 0;
    if (wanted) members[id].push_back(i);
  }
  return members;
}

}  // namespace

std::map<int, Eigen::Matrix3Xd> instance_points(const Scene& scene, const std::set<int>& only) {
  const PointCloud& cloud = scene.cloud;
  std::map<int, Eigen::Matrix3Xd> out;
  for (const auto& [id, indices] : instance_members(scene, only)) {
    Eigen::Matrix3Xf p(3, static_cast<Eigen::Index>(indices.size()));
    for (std::size_t k = 0; k < indices.size(); ++k)
      p.col(static_cast<Eigen::Index>(k)) = cloud.xyz.col(indices[k]);
    out.emplace(id, to_support_frame(scene.support, p));
  }
  return out;
}

std::map<int, RgbPoints> instance_colours(const Scene& scene) {
  const PointCloud& cloud = scene.cloud;
  std::map<int, RgbPoints> out;
  if (!cloud.has_rgb()) return out;
  for (const auto& [id, indices] : instance_members(scene, {})) {
    RgbPoints c(3, static_cast<Eigen::Index>(indices.size()));
    for (std::size_t k = 0; k < indices.size(); ++k)
      c.col(static_cast<Eigen::Index>(k)) = cloud.rgb.col(indices[k]);
    out.emplace(id, std::move(c));
  }
  return out;
}

std::vector<InstanceFootprint> instance_footprints(const Scene& scene, double below,
                                                   const std::set<int>& only) {
  if (!scene.support.valid())
    throw InputError("instance_footprints: the scene '" + scene.source + "' has no support plane");
  std::vector<InstanceFootprint> out;
  for (const auto& [id, s] : instance_points(scene, only)) {
    std::vector<Eigen::Index> kept;
    for (Eigen::Index k = 0; k < s.cols(); ++k) {
      if (s(2, k) >= -below) kept.push_back(k);
    }
    if (kept.empty()) continue;
    Eigen::Matrix3Xd above(3, static_cast<Eigen::Index>(kept.size()));
    for (std::size_t k = 0; k < kept.size(); ++k) above.col(static_cast<Eigen::Index>(k)) = s.col(kept[k]);
    out.push_back({id, static_cast<long>(s.cols()), footprint_of(above)});
  }
  return out;
}

}  // namespace gopla::geometry
