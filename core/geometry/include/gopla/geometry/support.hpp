// The support plane (PCL RANSAC) and the support frame of DESIGN §6.
#pragma once

#include "gopla/types/scene.hpp"

namespace gopla::geometry {

struct PlaneFitOptions {
  double distance_threshold = 0.01;  // metres
  int max_iterations = 500;
  // Only points whose normal is within this angle of the dominant plane; the
  // largest plane facing the camera wins.
  double max_tilt_degrees = 45;
};

// Fits the dominant plane facing the camera. Throws InputError when the cloud
// is empty or holds no plane.
[[nodiscard]] SupportFrame fit_support_plane(const PointCloud& cloud, const PlaneFitOptions& options = {});

// The support frame of a plane given in the camera frame (normal towards the camera).
[[nodiscard]] SupportFrame support_frame_from_plane(const Eigen::Vector3d& normal, double offset);

}  // namespace gopla::geometry
