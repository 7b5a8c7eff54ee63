// Feature construction shared by training and inference (features.hpp).
#include "gopla/nn/features.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "gopla/geometry/footprint.hpp"
#include "gopla/geometry/oriented_box.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::nn {

bool in_footprint_box(const Eigen::Vector3f& p, const AnchorQuery& box) {
  const float c = std::cos(box.yaw), s = std::sin(box.yaw);
  const float dx = p.x() - box.center.x(), dy = p.y() - box.center.y();
  // In the footprint box's own axes: inside when both local coordinates fit.
  const float lx = c * dx + s * dy, ly = -s * dx + c * dy;
  return std::abs(lx) <= 0.5F * box.size.x() + 0.01F && std::abs(ly) <= 0.5F * box.size.y() + 0.01F &&
         p.z() > 0.005F;
}

Eigen::MatrixXf point_features(const Eigen::Matrix3Xf& points, const AnchorQuery& anchor) {
  Eigen::MatrixXf f(kPointFeatureCount, points.cols());
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const Eigen::Vector3f p = points.col(i);
    f.col(i) << p.x() - anchor.center.x(), p.y() - anchor.center.y(), p.z() - anchor.center.z(), p.z(),
        in_footprint_box(p, anchor) ? 1.0F : 0.0F;
  }
  return f;
}

Eigen::VectorXf plan_geometry(const AnchorQuery& anchor, const Eigen::Vector3f& object_size) {
  Eigen::VectorXf g(kPlanGeometryCount);
  // A box's yaw is defined modulo π: the doubled angle makes yaw and yaw + π one input.
  g << anchor.center, anchor.size, std::cos(2 * anchor.yaw), std::sin(2 * anchor.yaw), object_size;
  return g;
}

namespace {

float percentile(std::vector<float> v, double q) {
  const auto k = static_cast<std::size_t>(std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

SceneFrame scene_frame(const Eigen::Matrix3Xf& points) {
  if (points.cols() == 0) throw InputError("scene_frame: no scene points");
  std::vector<float> xs(points.row(0).begin(), points.row(0).end());
  std::vector<float> ys(points.row(1).begin(), points.row(1).end());
  const float x0 = percentile(xs, 0.02), x1 = percentile(xs, 0.98);
  const float y0 = percentile(ys, 0.02), y1 = percentile(ys, 0.98);
  SceneFrame frame;
  frame.center = {0.5F * (x0 + x1), 0.5F * (y0 + y1)};
  frame.scale = std::max({0.5F * (x1 - x0), 0.5F * (y1 - y0), 0.1F});
  return frame;
}

AnchorQuery anchor_from_points(const Eigen::Matrix3Xf& points) {
  if (points.cols() == 0) throw InputError("anchor_from_points: the anchor has no scene points");
  // The box a detector reports (detections_from_scene): the minimum-area
  // rectangle of the footprint's hull, z over the points' height range.
  const geometry::Footprint f = geometry::footprint_of(points.cast<double>());
  const geometry::OrientedRect rect = geometry::min_area_rect(f.hull);
  AnchorQuery a;
  a.center = Eigen::Vector3d(rect.center.x(), rect.center.y(), (f.min_z + f.max_z) / 2).cast<float>();
  a.size = Eigen::Vector3d(rect.size.x(), rect.size.y(), f.max_z - f.min_z).cast<float>();
  a.yaw = static_cast<float>(rect.yaw);
  return a;
}

}  // namespace gopla::nn
