// The space just behind what the camera saw: one view shows only the front
// of each object, and its back half lies in the shadow of that front. A
// point that projects onto an observed obstacle pixel and lies behind that
// surface by less than `depth` is taken to be inside the object, as the
// TSDF collision cost's `occluded_depth` takes it (paper eq. 4); deeper
// behind it is unknown and counts as free. The exact check tests it with
// the depth image, per pixel, besides the point distances.
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "gopla/types/camera.hpp"
#include "gopla/types/scene.hpp"

namespace gopla::placement {

class OccludedSpace {
 public:
  OccludedSpace() = default;
  // `frame`: the depth image and intrinsics behind the scene's cloud;
  // `support`: its plane, pixels whose point lies within `clearance` of it
  // are the support, not an obstacle. `depth`: how far behind an observed
  // obstacle surface is solid (m). Inactive (collides nothing) when the frame
  // has no depth image matching its intrinsics, or depth is 0.
  OccludedSpace(const Frame& frame, const SupportFrame& support, double depth, double clearance);

  [[nodiscard]] bool active() const { return !surface_.empty(); }

  // Whether any of `points` (support frame) lies behind an observed obstacle
  // surface by more than `skin` and less than the depth. What is within
  // `skin` of the surface is the point-distance check's to judge.
  [[nodiscard]] bool collides(const Eigen::Matrix3Xd& points, double skin) const;

 private:
  CameraIntrinsics camera_;
  Eigen::Isometry3d T_camera_support_ = Eigen::Isometry3d::Identity();
  double depth_ = 0;
  std::vector<float> surface_;  // per pixel, row-major: the obstacle's depth (m), 0 = none
};

}  // namespace gopla::placement
