// The support plane (PCL RANSAC) and the support frame of DESIGN §6.
#pragma once

#include <optional>

#include <Eigen/Core>

#include "gopla/types/scene.hpp"

namespace gopla::geometry {

struct PlaneFitOptions {
  double distance_threshold = 0.01;  // metres: inlier band of RANSAC and of the refit
  int max_iterations = 500;          // RANSAC iterations
  // When set (camera frame, e.g. -y for a camera held level, or the reversed
  // gravity of an IMU), only planes whose normal lies within max_tilt_degrees of
  // it are considered (PCL's SACMODEL_PERPENDICULAR_PLANE); otherwise the
  // largest plane wins (SACMODEL_PLANE).
  std::optional<Eigen::Vector3d> up;
  double max_tilt_degrees = 45;
  // RANSAC runs on an even subset of at most this many points; the inliers are
  // then counted, and the plane refitted (least squares), on every point.
  long max_points = 30000;
  long min_inliers = 100;  // fewer means "no plane"
};

// Fits the dominant plane of `cloud` (camera frame) and returns its support
// frame, normal towards the camera (at the origin), origin at the projection of
// the inliers' centroid. Non-finite points are ignored. Throws InputError when
// the cloud is empty or holds no plane.
[[nodiscard]] SupportFrame fit_support_plane(const PointCloud& cloud, const PlaneFitOptions& options = {});

// The support frame (DESIGN §6) of the plane normal · p + offset = 0 given in the
// camera frame: the normal is flipped if needed to face the camera (offset > 0);
// z = that normal; y = the camera's viewing direction (+z) projected on the plane
// (or, for a camera looking straight down at it, the image's up direction -y);
// x = y × z, to the viewer's right. The origin is the projection of
// `origin_near` on the plane; by default the point where the optical axis meets
// the plane, or the foot of the perpendicular from the camera when the axis
// misses it. `inliers` is left 0. Throws InputError on a zero normal.
[[nodiscard]] SupportFrame support_frame_from_plane(const Eigen::Vector3d& normal, double offset,
                                                    const std::optional<Eigen::Vector3d>& origin_near = {});

// Signed height of camera-frame points above the support plane (metres).
[[nodiscard]] double height_above(const SupportFrame& support, const Eigen::Vector3d& p_camera);

// Camera-frame points expressed in the support frame (x right, y away, z up).
[[nodiscard]] Eigen::Matrix3Xd to_support_frame(const SupportFrame& support,
                                                const Eigen::Matrix3Xf& p_camera);

}  // namespace gopla::geometry
