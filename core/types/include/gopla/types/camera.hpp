// Pinhole camera intrinsics (OpenCV convention: x right, y down, z forward).
#pragma once

#include <cmath>
#include <cstdint>

#include <Eigen/Core>

namespace gopla {

struct CameraIntrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  int width = 0, height = 0;
  double depth_scale = 0.001;  // metres per depth unit (uint16 millimetres by default)

  [[nodiscard]] bool valid() const { return fx > 0 && fy > 0 && width > 0 && height > 0; }

  // Pixel (u, v) of a camera-frame point; z must be positive.
  [[nodiscard]] Eigen::Vector2d project(const Eigen::Vector3d& p) const {
    return {fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy};
  }
  // Camera-frame point at pixel (u, v) and depth z (metres).
  [[nodiscard]] Eigen::Vector3d unproject(double u, double v, double z) const {
    return {(u - cx) * z / fx, (v - cy) * z / fy, z};
  }
};

// A depth in metres as depth units of `depth_scale` metres (DepthImage), 0
// (invalid) when it is NaN, infinite, non-positive or beyond 65535 units.
[[nodiscard]] inline std::uint16_t depth_units(double metres, double depth_scale) {
  const double d = std::round(metres / depth_scale);
  return std::isfinite(d) && d >= 1 && d <= 65535 ? static_cast<std::uint16_t>(d) : 0;
}

}  // namespace gopla
