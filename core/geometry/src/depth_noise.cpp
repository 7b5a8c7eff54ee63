#include "gopla/geometry/depth_noise.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "gopla/kernel/error.hpp"
#include "procedural_random.hpp"

namespace gopla::geometry {

double axial_sigma(const DepthNoiseOptions& options, double z) {
  const double dz = z - options.axial_z0;
  return options.axial_a + options.axial_b * dz * dz;
}

double quantise_depth(const DepthNoiseOptions& options, double z) {
  if (options.quantisation == DepthQuantisation::None || !(z > 0)) return z;
  const double fb = options.disparity_focal_px * options.baseline;
  const double step = options.disparity_step_px;
  const double disparity = std::round(fb / z / step) * step;
  return disparity > 0 ? fb / disparity : 0.0;
}

void add_depth_noise(DepthImage& depth, const CameraIntrinsics& camera, const DepthNoiseOptions& options,
                     std::uint64_t seed) {
  if (depth.width != camera.width || depth.height != camera.height || depth.channels != 1) {
    throw InputError("add_depth_noise: the depth image is " + std::to_string(depth.width) + "x" +
                     std::to_string(depth.height) + "x" + std::to_string(depth.channels) + ", the camera " +
                     std::to_string(camera.width) + "x" + std::to_string(camera.height));
  }
  if (!(camera.depth_scale > 0)) throw InputError("add_depth_noise: the depth scale must be positive");
  const int w = depth.width, h = depth.height;
  const std::vector<std::uint16_t> clean = depth.data;
  auto at = [&](int u, int v) { return clean[static_cast<std::size_t>(v) * w + u]; };
  const double scale = camera.depth_scale;
  detail::RandomDraw draw(seed);

  // Edge drop-out on the clean image: a jump to a neighbour, or an invalid neighbour.
  auto on_edge = [&](int u, int v) {
    const double z = at(u, v) * scale;
    for (int r = 1; r <= options.edge_width_px; ++r) {
      const int nu[4] = {u - r, u + r, u, u};
      const int nv[4] = {v, v, v - r, v + r};
      for (int k = 0; k < 4; ++k) {
        if (nu[k] < 0 || nu[k] >= w || nv[k] < 0 || nv[k] >= h) continue;
        const std::uint16_t n = at(nu[k], nv[k]);
        if (n == 0 || std::abs(n * scale - z) > options.edge_jump_ratio * z) return true;
      }
    }
    return false;
  };

  const double lateral = std::max(options.lateral_sigma_px, 0.0);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      std::uint16_t& out = depth.data[static_cast<std::size_t>(v) * w + u];
      // Every pixel consumes the same draws, valid or not, so that the noise
      // of a pixel does not depend on the rest of the image.
      const double edge_draw = draw.unit();
      const double axial_draw = draw.normal();
      int su = u, sv = v;
      if (lateral > 0) {
        su = std::clamp(u + static_cast<int>(std::lround(lateral * draw.normal())), 0, w - 1);
        sv = std::clamp(v + static_cast<int>(std::lround(lateral * draw.normal())), 0, h - 1);
      }
      if (at(su, sv) == 0) {
        out = 0;
        continue;
      }
      if (options.edge_dropout > 0 && edge_draw < options.edge_dropout && on_edge(su, sv)) {
        out = 0;
        continue;
      }
      double z = at(su, sv) * scale;
      if (z < options.min_range || z > options.max_range) {
        out = 0;
        continue;
      }
      z += axial_sigma(options, z) * axial_draw;
      z = quantise_depth(options, z);
      const double units = std::round(z / scale);
      out = units >= 1 && units <= 65535 ? static_cast<std::uint16_t>(units) : 0;
    }
  }
}

}  // namespace gopla::geometry
