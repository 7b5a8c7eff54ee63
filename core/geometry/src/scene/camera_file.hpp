// Private: a scene directory's camera.yaml, in gopla's own form (fx fy cx cy
// width height ...) or as a ROS camera_info YAML (image_width,
// camera_matrix, distortion_model, distortion_coefficients, ...).
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "gopla/types/scene.hpp"

namespace gopla::geometry::detail {

struct CameraFile {
  CameraIntrinsics camera;
  std::optional<Eigen::Isometry3d> T_world_camera;
  // A ROS file's lens distortion: "plumb_bob" (k1 k2 p1 p2 [k3]) or
  // "rational_polynomial" (k1 k2 p1 p2 k3 k4 k5 k6) in OpenCV's order; empty
  // or all zero when the images are already undistorted.
  std::string distortion_model;
  std::vector<double> distortion;
  [[nodiscard]] bool distorted() const;
};

// Throws InputError naming the file, line and field: unknown fields, a
// missing one, a field of view outside 2-175 degrees, a principal point
// outside the image, more pixels than limits::kImagePixels, a depth_scale
// that is not metres per unit; for ROS files also a skewed or non-pinhole
// camera matrix, a rectification that is not the identity (a stereo pair's
// rectified view), and a distortion model gopla cannot undo.
[[nodiscard]] CameraFile read_camera_file(const std::filesystem::path& file);

// A rigid transform: finite, rotation orthonormal (to 1e-4) and proper, last
// row 0 0 0 1 (to 1e-9).
[[nodiscard]] bool is_rigid(const Eigen::Matrix4d& m);

// Where an intrinsic came from, for the messages: "FILE:LINE:COL" (or what
// else names it) and the name the source gives it ("fx", "camera_matrix[0]").
struct IntrinsicOrigin {
  std::string at;
  std::string name;
};

// The checks every camera passes, wherever it comes from: whole positive
// sizes within limits::kImagePixels, finite positive focal lengths giving a
// field of view of 2-175 degrees, the principal point inside the image.
// Throws InputError at origin(key) of the first value refused.
[[nodiscard]] CameraIntrinsics checked_intrinsics(
    double fx, double fy, double cx, double cy, double width, double height,
    const std::function<IntrinsicOrigin(const std::string&)>& origin);

}  // namespace gopla::geometry::detail
