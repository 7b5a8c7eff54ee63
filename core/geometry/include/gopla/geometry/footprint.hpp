// Footprints on the support plane and the relation of one to another.
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <vector>

#include <Eigen/Core>

#include "gopla/types/relation.hpp"
#include "gopla/types/scene.hpp"

namespace gopla::geometry {

struct Footprint {
  std::vector<Eigen::Vector2d>
      hull;  // convex hull in the support frame, counter-clockwise, no collinear points
  Eigen::Vector2d center =
      Eigen::Vector2d::Zero();  // centroid of the hull polygon (of its vertices if degenerate)
  double area = 0;
  Eigen::Vector2d lower = Eigen::Vector2d::Zero(), upper = Eigen::Vector2d::Zero();  // axis-aligned bounds
  double min_z = 0, max_z = 0;  // height range of the points above the plane

  [[nodiscard]] Eigen::Vector2d extent() const { return upper - lower; }
};

// 2D convex hull (Andrew's monotone chain), counter-clockwise from the lowest-x point.
[[nodiscard]] std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> points);

// Footprint of points given in the support frame (x, y on the plane, z up).
// Throws InputError when there are no points.
[[nodiscard]] Footprint footprint_of(const Eigen::Matrix3Xd& points_support);

// Shortest distance between two convex polygons (counter-clockwise; a point or
// a segment is allowed); 0 when they touch or overlap.
[[nodiscard]] double polygon_distance(const std::vector<Eigen::Vector2d>& a,
                                      const std::vector<Eigen::Vector2d>& b);

struct RelationMeasure {
  double angle = 0;                   // of (object centre - anchor centre), radians from +x, in (-π, π]
  Relation sector = Relation::Right;  // the 45° sector holding `angle` (relation_for_angle)
  double gap = 0;                     // shortest distance between the two hulls (0 if they overlap)
  bool overlapping = false;           // the hulls intersect (or touch)
  // `On` when the hulls overlap and the object's lowest point is no lower than
  // `on_tolerance` below the anchor's top; otherwise `sector`.
  Relation relation = Relation::Right;
};

// Where `object` lies relative to `anchor` (DESIGN §6).
[[nodiscard]] RelationMeasure relation_between(const Footprint& anchor, const Footprint& object,
                                               double on_tolerance = 0.02);

// Footprint of one instance of a scene with a fitted support.
struct InstanceFootprint {
  int id = 0;
  long points = 0;  // points of the instance in the scene cloud
  Footprint footprint;
};

// The points of every labelled instance of `scene` except the support (ids
// other than 0 and scene.support_instance), in the support frame, by id;
// empty when the cloud has no instance ids. The scene must have a support.
// With `only`, exactly the instances it names (the support too, if named).
[[nodiscard]] std::map<int, Eigen::Matrix3Xd> instance_points(const Scene& scene,
                                                              const std::set<int>& only = {});

// The colours of every labelled instance's points except the support, by id,
// in the order of instance_points (the appearance descriptor's input);
// empty when the cloud has no instance ids or no colours.
using RgbPoints = Eigen::Matrix<std::uint8_t, 3, Eigen::Dynamic>;
[[nodiscard]] std::map<int, RgbPoints> instance_colours(const Scene& scene);

// Footprints of every labelled instance of `scene` except the support (or of
// those `only` names), by id. Points more than `below` metres under the plane
// are left out (sensor noise and mislabelled background). Throws InputError
// when the scene has no support.
[[nodiscard]] std::vector<InstanceFootprint> instance_footprints(const Scene& scene, double below = 0.02,
                                                                 const std::set<int>& only = {});

}  // namespace gopla::geometry
