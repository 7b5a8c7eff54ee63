#include "gopla/datagen/rectangles.hpp"

#include <algorithm>

#include <Eigen/Geometry>

namespace gopla::datagen {

RectCorners rect_corners(const Eigen::Vector2d& c, const Eigen::Vector2d& half, double yaw) {
  const Eigen::Rotation2Dd R(yaw);
  return {c + R * Eigen::Vector2d(half.x(), half.y()), c + R * Eigen::Vector2d(-half.x(), half.y()),
          c + R * Eigen::Vector2d(-half.x(), -half.y()), c + R * Eigen::Vector2d(half.x(), -half.y())};
}

bool rects_overlap(const RectCorners& a, const RectCorners& b, double gap) {
  for (const RectCorners* f : {&a, &b}) {
    for (int e = 0; e < 2; ++e) {
      const Eigen::Vector2d axis = ((*f)[e + 1] - (*f)[e]).normalized();
      double amin = 1e9, amax = -1e9, bmin = 1e9, bmax = -1e9;
      for (const auto& p : a) amin = std::min(amin, axis.dot(p)), amax = std::max(amax, axis.dot(p));
      for (const auto& p : b) bmin = std::min(bmin, axis.dot(p)), bmax = std::max(bmax, axis.dot(p));
      if (amax + gap < bmin || bmax + gap < amin) return false;
    }
  }
  return true;
}

}  // namespace gopla::datagen
