#include "gopla/geometry/appearance_descriptor.hpp"

#include <algorithm>
#include <cmath>

#include "gopla/kernel/error.hpp"

namespace gopla::geometry {
namespace {

// The q-quantile (0..1) of v (reordered).
float quantile(std::vector<float>& v, double q) {
  if (v.empty()) return 0;
  const auto k = static_cast<std::ptrdiff_t>(std::lround(q * static_cast<double>(v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[static_cast<std::size_t>(k)];
}

float share(const std::vector<float>& v, float above) {
  if (v.empty()) return 0;
  const auto n = std::count_if(v.begin(), v.end(), [&](float x) { return x > above; });
  return static_cast<float>(n) / static_cast<float>(v.size());
}

}  // namespace

std::vector<float> appearance_descriptor(const RgbPoints& rgb) {
  const Eigen::Index n = rgb.cols();
  if (n < 10) throw InputError("appearance_descriptor: " + std::to_string(n) + " pixels, at least 10 needed");
  std::vector<float> intensity(static_cast<std::size_t>(n)), saturation(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3f c = rgb.col(i).cast<float>();
    intensity[static_cast<std::size_t>(i)] = c.sum() / 3.0f;
    const float top = c.maxCoeff();
    saturation[static_cast<std::size_t>(i)] = top > 0 ? (top - c.minCoeff()) / top : 0.0f;
  }
  std::vector<float> sorted = intensity;
  const float bright = std::max(1.0f, quantile(sorted, 0.95));
  const float i20 = quantile(sorted, 0.2), i50 = std::max(1.0f, quantile(sorted, 0.5)),
              i80 = quantile(sorted, 0.8);

  // Chromaticity (r, g) of the pixels bright enough to have one.
  std::vector<Eigen::Vector2f> chroma;
  chroma.reserve(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    if (intensity[static_cast<std::size_t>(i)] < 0.08f * bright) continue;
    const Eigen::Vector3f c = rgb.col(i).cast<float>();
    chroma.emplace_back(c[0] / c.sum(), c[1] / c.sum());
  }
  std::vector<float> distance;
  if (!chroma.empty()) {
    std::vector<float> r, g;
    for (const auto& c : chroma) {
      r.push_back(c[0]);
      g.push_back(c[1]);
    }
    const Eigen::Vector2f middle(quantile(r, 0.5), quantile(g, 0.5));
    for (const auto& c : chroma) distance.push_back((c - middle).norm());
  }
  std::vector<float> off(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < off.size(); ++i) off[i] = std::abs(intensity[i] - i50) / i50;
  const float dark = 0.25f * bright;
  const auto dark_count =
      std::count_if(intensity.begin(), intensity.end(), [&](float v) { return v < dark; });

  std::vector<float> d = distance;
  std::vector<float> out(kAppearanceDescriptorSize, 0.0f);
  out[0] = quantile(d, 0.5);
  out[1] = quantile(d, 0.8);
  out[2] = share(distance, 0.06f);
  out[3] = share(distance, 0.15f);
  out[4] = std::min(3.0f, (i80 - i20) / i50);
  out[5] = share(off, 1.0f / 3.0f);
  out[6] = static_cast<float>(dark_count) / static_cast<float>(n);
  out[7] = quantile(saturation, 0.5);
  return out;
}

}  // namespace gopla::geometry
