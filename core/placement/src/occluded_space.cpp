#include "gopla/placement/occluded_space.hpp"

#include <cmath>

#include "gopla/kernel/error.hpp"

namespace gopla::placement {

OccludedSpace::OccludedSpace(const Frame& frame, const SupportFrame& support, double depth, double clearance)
    : camera_(frame.camera), T_camera_support_(support.T_camera_support), depth_(depth) {
  if (!(depth >= 0) || !std::isfinite(depth))
    throw InputError("OccludedSpace: the depth must be finite and >= 0");
  const CameraIntrinsics& cam = frame.camera;
  const auto pixels = static_cast<std::size_t>(cam.width) * static_cast<std::size_t>(cam.height);
  if (depth == 0 || !cam.valid() || !support.valid() || frame.depth.width != cam.width ||
      frame.depth.height != cam.height || frame.depth.data.size() != pixels)
    return;
  surface_.assign(pixels, 0.0F);
  const Eigen::Vector3d normal = support.normal;
  for (int v = 0; v < cam.height; ++v) {
    for (int u = 0; u < cam.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * cam.width + u;
      const double z = frame.depth.data[i] * cam.depth_scale;
      if (!(z > 0)) continue;
      const Eigen::Vector3d p = cam.unproject(u, v, z);
      if (normal.dot(p) + support.offset > clearance) surface_[i] = static_cast<float>(z);
    }
  }
}

bool OccludedSpace::collides(const Eigen::Matrix3Xd& points, double skin) const {
  if (surface_.empty()) return false;
  for (Eigen::Index k = 0; k < points.cols(); ++k) {
    const Eigen::Vector3d p = T_camera_support_ * points.col(k);
    if (!p.allFinite()) return true;  // a pose that is no pose is not free
    if (!(p.z() > 0)) continue;
    const Eigen::Vector2d uv = camera_.project(p);
    const long u = std::lround(uv.x()), v = std::lround(uv.y());
    if (u < 0 || v < 0 || u >= camera_.width || v >= camera_.height) continue;
    const float seen = surface_[static_cast<std::size_t>(v) * camera_.width + static_cast<std::size_t>(u)];
    if (seen == 0) continue;
    const double behind = p.z() - seen;
    if (behind > skin && behind < depth_) return true;
  }
  return false;
}

}  // namespace gopla::placement
