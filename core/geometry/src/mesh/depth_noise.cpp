#include "gopla/geometry/depth_noise.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "gopla/kernel/error.hpp"

namespace gopla::geometry {

namespace {

// Counter-based draws: pixel p's 64 random bits are SplitMix64 of (seed, p),
// so a pixel's noise depends on the seed and its position only, and costs one
// hash instead of seven Mersenne-Twister draws with a log and a cosine each
// (the noise was a fifth of a generated sample's time).
std::uint64_t pixel_bits(std::uint64_t seed, std::uint64_t pixel) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (pixel + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// Standard normal deviates from 12 random bits: the inverse normal CDF at the
// 4096 cell centres (|z| <= 3.5; the variance is 0.994 of the true one).
class NormalTable {
 public:
  NormalTable() {
    for (int i = 0; i < kSize; ++i) values_[i] = inverse_cdf((i + 0.5) / kSize);
  }
  [[nodiscard]] double operator()(std::uint64_t bits12) const { return values_[bits12 & (kSize - 1)]; }

 private:
  static constexpr int kSize = 4096;
  // Inverse of the standard normal CDF by bisection on erfc (once, at start-up).
  static double inverse_cdf(double p) {
    double lo = -10, hi = 10;
    for (int k = 0; k < 80; ++k) {
      const double mid = 0.5 * (lo + hi);
      (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
  double values_[kSize];
};

// Unit-variance draws shared over blocks of (2r+1)^2 pixels: each pixel's
// independent draw (the same bits as without correlation) summed over the
// block around it by two running-sum passes, divided by the square root of
// the block's size (smaller at the image border).
std::vector<float> correlated_draws(int w, int h, int r, std::uint64_t seed, const NormalTable& normal) {
  const auto at = [w](int u, int v) { return static_cast<std::size_t>(v) * w + u; };
  std::vector<float> rows(static_cast<std::size_t>(w) * h), out(rows.size());
  std::vector<double> prefix(static_cast<std::size_t>(std::max(w, h)) + 1);
  for (int v = 0; v < h; ++v) {
    prefix[0] = 0;
    for (int u = 0; u < w; ++u)
      prefix[u + 1] = prefix[u] + normal(pixel_bits(seed, static_cast<std::uint64_t>(at(u, v))));
    for (int u = 0; u < w; ++u) {
      const int lo = std::max(u - r, 0), hi = std::min(u + r, w - 1);
      rows[at(u, v)] = static_cast<float>((prefix[hi + 1] - prefix[lo]) / std::sqrt(hi - lo + 1.0));
    }
  }
  for (int u = 0; u < w; ++u) {
    prefix[0] = 0;
    for (int v = 0; v < h; ++v) prefix[v + 1] = prefix[v] + rows[at(u, v)];
    for (int v = 0; v < h; ++v) {
      const int lo = std::max(v - r, 0), hi = std::min(v + r, h - 1);
      out[at(u, v)] = static_cast<float>((prefix[hi + 1] - prefix[lo]) / std::sqrt(hi - lo + 1.0));
    }
  }
  return out;
}

}  // namespace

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
                     std::uint64_t seed, InstanceImage* instances) {
  if (depth.width != camera.width || depth.height != camera.height || depth.channels != 1) {
    throw InputError("add_depth_noise: the depth image is " + std::to_string(depth.width) + "x" +
                     std::to_string(depth.height) + "x" + std::to_string(depth.channels) + ", the camera " +
                     std::to_string(camera.width) + "x" + std::to_string(camera.height));
  }
  if (!(camera.depth_scale > 0)) throw InputError("add_depth_noise: the depth scale must be positive");
  if (instances != nullptr && instances->empty()) instances = nullptr;
  if (instances != nullptr &&
      (instances->width != camera.width || instances->height != camera.height || instances->channels != 1)) {
    throw InputError("add_depth_noise: the instance image is " + std::to_string(instances->width) + "x" +
                     std::to_string(instances->height) + "x" + std::to_string(instances->channels) +
                     ", the camera " + std::to_string(camera.width) + "x" + std::to_string(camera.height));
  }
  const std::vector<std::uint16_t> clean_ids =
      instances != nullptr ? instances->data : std::vector<std::uint16_t>{};
  const int w = depth.width, h = depth.height;
  const std::vector<std::uint16_t> clean = depth.data;
  auto at = [&](int u, int v) { return clean[static_cast<std::size_t>(v) * w + u]; };
  const double scale = camera.depth_scale;
  static const NormalTable normal;
  if (options.axial_correlation_px < 0)
    throw InputError("add_depth_noise: axial_correlation_px must be 0 or more, not " +
                     std::to_string(options.axial_correlation_px));
  const std::vector<float> shared = options.axial_correlation_px > 0
                                        ? correlated_draws(w, h, options.axial_correlation_px, seed, normal)
                                        : std::vector<float>{};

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
      // 64 bits per pixel: 12 for each of three normals, 28 for the edge draw.
      const std::uint64_t bits = pixel_bits(seed, static_cast<std::uint64_t>(v) * w + u);
      const double axial_draw =
          shared.empty() ? normal(bits) : static_cast<double>(shared[static_cast<std::size_t>(v) * w + u]);
      const double edge_draw = static_cast<double>(bits >> 36) * 0x1.0p-28;
      int su = u, sv = v;
      if (lateral > 0) {
        su = std::clamp(u + static_cast<int>(std::lround(lateral * normal(bits >> 12))), 0, w - 1);
        sv = std::clamp(v + static_cast<int>(std::lround(lateral * normal(bits >> 24))), 0, h - 1);
      }
      if (instances != nullptr)
        instances->data[static_cast<std::size_t>(v) * w + u] =
            clean_ids[static_cast<std::size_t>(sv) * w + su];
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
