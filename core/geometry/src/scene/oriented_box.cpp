#include "gopla/geometry/oriented_box.hpp"

#include <cmath>
#include <numbers>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace gopla::geometry {

OrientedRect min_area_rect(const std::vector<Eigen::Vector2d>& points) {
  OrientedRect out;
  if (points.empty()) return out;
  // Relative to the mean: OpenCV works in float, and metres far from the origin lose digits.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  std::vector<cv::Point2f> rel;
  rel.reserve(points.size());
  for (const auto& p : points)
    rel.emplace_back(static_cast<float>(p.x() - mean.x()), static_cast<float>(p.y() - mean.y()));
  const cv::RotatedRect rect = cv::minAreaRect(rel);
  // Read the sides from the corners rather than from OpenCV's angle convention
  // (which changed between versions).
  cv::Point2f corner[4];
  rect.points(corner);
  const Eigen::Vector2d a(corner[1].x - corner[0].x, corner[1].y - corner[0].y);
  const Eigen::Vector2d b(corner[2].x - corner[1].x, corner[2].y - corner[1].y);
  const Eigen::Vector2d& along = a.norm() >= b.norm() ? a : b;
  out.center = mean + Eigen::Vector2d(rect.center.x, rect.center.y);
  out.size = Eigen::Vector2d(std::max(a.norm(), b.norm()), std::min(a.norm(), b.norm()));
  double yaw = along.norm() > 0 ? std::atan2(along.y(), along.x()) : 0.0;
  // A rectangle's axis has no sign: fold into (-π/2, π/2].
  if (yaw > std::numbers::pi / 2) yaw -= std::numbers::pi;
  if (yaw <= -std::numbers::pi / 2) yaw += std::numbers::pi;
  out.yaw = yaw;
  return out;
}

}  // namespace gopla::geometry
