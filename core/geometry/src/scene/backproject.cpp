#include "gopla/geometry/backproject.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "gopla/kernel/error.hpp"

namespace gopla::geometry {

PointCloud backproject(const Frame& frame, int stride, double min_z, double max_z) {
  const CameraIntrinsics& cam = frame.camera;
  if (!cam.valid()) throw InputError("backproject: the frame has no valid camera intrinsics");
  if (frame.depth.width != cam.width || frame.depth.height != cam.height ||
      frame.depth.data.size() != static_cast<std::size_t>(cam.width) * cam.height) {
    throw InputError("backproject: depth is " + std::to_string(frame.depth.width) + "x" +
                     std::to_string(frame.depth.height) + ", the camera " + std::to_string(cam.width) + "x" +
                     std::to_string(cam.height));
  }
  if (!(cam.depth_scale > 0)) throw InputError("backproject: the depth scale must be positive");
  if (stride < 1) stride = 1;
  const bool colour = frame.rgb.width == cam.width && frame.rgb.height == cam.height &&
                      frame.rgb.channels == 3 &&
                      frame.rgb.data.size() == static_cast<std::size_t>(cam.width) * cam.height * 3;
  const bool labels = frame.instances.width == cam.width && frame.instances.height == cam.height &&
                      frame.instances.data.size() == static_cast<std::size_t>(cam.width) * cam.height;

  // The valid range in raw depth units, so that counting and filling agree exactly.
  const double lo = std::max(1.0, std::ceil(min_z / cam.depth_scale));
  const double hi = std::min(65535.0, std::floor(max_z / cam.depth_scale));
  if (lo > hi) return {};
  const auto raw_lo = static_cast<std::uint16_t>(lo), raw_hi = static_cast<std::uint16_t>(hi);
  auto valid = [&](std::uint16_t d) { return d >= raw_lo && d <= raw_hi; };

  Eigen::Index n = 0;
  for (int v = 0; v < cam.height; v += stride) {
    const std::uint16_t* row = &frame.depth.data[static_cast<std::size_t>(v) * cam.width];
    for (int u = 0; u < cam.width; u += stride) n += valid(row[u]) ? 1 : 0;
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
  float* xyz = cloud.xyz.data();
  std::uint8_t* rgb = cloud.rgb.data();
  int* ids = cloud.instance.data();
  Eigen::Index k = 0;
  for (int v = 0; v < cam.height; v += stride) {
    const std::size_t row_start = static_cast<std::size_t>(v) * cam.width;
    const std::uint16_t* row = &frame.depth.data[row_start];
    const float y_over_z = (static_cast<float>(v) - cy) * inv_fy;
    for (int u = 0; u < cam.width; u += stride) {
      if (!valid(row[u])) continue;
      const float z = static_cast<float>(row[u]) * scale;
      xyz[3 * k] = (static_cast<float>(u) - cx) * inv_fx * z;
      xyz[3 * k + 1] = y_over_z * z;
      xyz[3 * k + 2] = z;
      if (colour) {
        const std::uint8_t* px = &frame.rgb.data[(row_start + u) * 3];
        rgb[3 * k] = px[0];
        rgb[3 * k + 1] = px[1];
        rgb[3 * k + 2] = px[2];
      }
      if (labels) ids[k] = frame.instances.data[row_start + u];
      ++k;
    }
  }
  return cloud;
}

}  // namespace gopla::geometry
