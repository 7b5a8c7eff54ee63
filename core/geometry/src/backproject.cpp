#include "gopla/geometry/backproject.hpp"

#include <cmath>

#include "gopla/kernel/error.hpp"

namespace gopla::geometry {

PointCloud backproject(const Frame& frame, int stride, double min_z, double max_z) {
  const CameraIntrinsics& cam = frame.camera;
  if (!cam.valid()) throw InputError("backproject: the frame has no valid camera intrinsics");
  if (frame.depth.width != cam.width || frame.depth.height != cam.height) {
    throw InputError("backproject: depth is " + std::to_string(frame.depth.width) + "x" +
                     std::to_string(frame.depth.height) + ", the camera " + std::to_string(cam.width) + "x" +
                     std::to_string(cam.height));
  }
  if (stride < 1) stride = 1;
  const bool colour = frame.rgb.width == cam.width && frame.rgb.height == cam.height && frame.rgb.channels == 3;
  const bool labels = frame.instances.width == cam.width && frame.instances.height == cam.height;

  // Count first so that the arrays are allocated once.
  Eigen::Index n = 0;
  for (int v = 0; v < cam.height; v += stride) {
    for (int u = 0; u < cam.width; u += stride) {
      const double z = frame.depth.at(u, v) * cam.depth_scale;
      n += (frame.depth.at(u, v) != 0 && z >= min_z && z <= max_z) ? 1 : 0;
    }
  }
  PointCloud cloud;
  cloud.xyz.resize(3, n);
  if (colour) cloud.rgb.resize(3, n);
  if (labels) cloud.instance.resize(n);
  const float inv_fx = static_cast<float>(1.0 / cam.fx);
  const float inv_fy = static_cast<float>(1.0 / cam.fy);
  const auto cx = static_cast<float>(cam.cx);
  const auto cy = static_cast<float>(cam.cy);
  const auto scale = static_cast<float>(cam.depth_scale);
  Eigen::Index k = 0;
  for (int v = 0; v < cam.height; v += stride) {
    const std::uint16_t* row = &frame.depth.data[static_cast<std::size_t>(v) * cam.width];
    for (int u = 0; u < cam.width; u += stride) {
      if (row[u] == 0) continue;
      const float z = static_cast<float>(row[u]) * scale;
      if (z < min_z || z > max_z) continue;
      cloud.xyz.col(k) << (static_cast<float>(u) - cx) * z * inv_fx, (static_cast<float>(v) - cy) * z * inv_fy, z;
      if (colour) {
        for (int c = 0; c < 3; ++c) cloud.rgb(c, k) = frame.rgb.at(u, v, c);
      }
      if (labels) cloud.instance(k) = frame.instances.at(u, v);
      ++k;
    }
  }
  return cloud;
}

}  // namespace gopla::geometry
