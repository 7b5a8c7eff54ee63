// Footprints on the support plane and the relation of one to another.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "gopla/types/relation.hpp"

namespace gopla::geometry {

struct Footprint {
  std::vector<Eigen::Vector2d> hull;  // convex hull in the support frame, counter-clockwise
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  // centroid of the hull polygon
  double area = 0;
  double min_z = 0, max_z = 0;  // height range of the points above the plane
};

// Footprint of points given in the support frame (x, y on the plane, z up).
[[nodiscard]] Footprint footprint_of(const Eigen::Matrix3Xd& points_support);

struct RelationMeasure {
  double angle = 0;  // of (object centre - anchor centre), radians from +x
  Relation sector = Relation::Right;  // the 45° sector holding `angle`
  double gap = 0;    // shortest distance between the two hulls (0 if they overlap)
  bool overlapping = false;
};

// Where `object` lies relative to `anchor` (DESIGN §6).
[[nodiscard]] RelationMeasure relation_between(const Footprint& anchor, const Footprint& object);

}  // namespace gopla::geometry
