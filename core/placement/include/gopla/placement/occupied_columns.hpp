// The space under what the camera saw: on a table top every observed point
// rests on something, so the column from the support plane up to the point
// is taken, whether the camera saw its sides or not (the inside of a book
// under its cover, an object hidden behind a taller one's top). A height map
// on the support plane holds, per cell, the highest observed point within
// `reach` of it; an object point collides when it is no higher than that
// plus the tolerance. The exact check tests it with the point distances.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace gopla::placement {

class OccupiedColumns {
 public:
  OccupiedColumns() = default;
  // `points`: obstacle points in the support frame (z = height above the
  // plane). `reach`: how far from a point (in x, y) its column counts;
  // `cell`: the map's resolution (m).
  OccupiedColumns(const Eigen::Matrix3Xf& points, double reach, double cell);

  // The highest observed point within `reach` of (x, y) (about: the cells are
  // `cell` wide), or -infinity when there is none.
  [[nodiscard]] float height_at(double x, double y) const;

  // Whether any of `points` (support frame) is no higher than the columns
  // under it plus `tolerance`.
  [[nodiscard]] bool collides(const Eigen::Matrix3Xd& points, double tolerance) const;

 private:
  double cell_ = 0.005;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  int width_ = 0, height_ = 0;
  std::vector<float> top_;  // row-major, -infinity where nothing is near
};

}  // namespace gopla::placement
