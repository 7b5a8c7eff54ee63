// The minimum-area rectangle around a footprint on the support plane: the box
// detectors report, and the anchor box the learned mapper is trained on.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace gopla::geometry {

struct OrientedRect {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  // Extent along the rectangle's own axes: x is the longer side (x >= y).
  Eigen::Vector2d size = Eigen::Vector2d::Zero();
  double yaw = 0;  // angle of the rectangle's x axis from the frame's +x, in (-π/2, π/2]
};

// Minimum-area enclosing rectangle of 2D points (OpenCV's rotating calipers).
// One point gives a zero-size rectangle at it; no points, a zero rectangle.
[[nodiscard]] OrientedRect min_area_rect(const std::vector<Eigen::Vector2d>& points);

}  // namespace gopla::geometry
