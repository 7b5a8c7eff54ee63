#include "gopla/geometry/surface_print.hpp"

#include <algorithm>
#include <cmath>

#include "gopla/types/rng.hpp"

namespace gopla::geometry {
namespace {

Eigen::Vector3f from_hsv(double hue, double saturation, double value) {
  const double h = std::fmod(hue, 1.0) * 6.0;
  const int sector = static_cast<int>(h) % 6;
  const double f = h - std::floor(h);
  const double p = value * (1 - saturation), q = value * (1 - saturation * f),
               t = value * (1 - saturation * (1 - f));
  double r = value, g = t, b = p;
  switch (sector) {
    case 1:
      r = q;
      g = value;
      b = p;
      break;
    case 2:
      r = p;
      g = value;
      b = t;
      break;
    case 3:
      r = p;
      g = q;
      b = value;
      break;
    case 4:
      r = t;
      g = p;
      b = value;
      break;
    case 5:
      r = value;
      g = p;
      b = q;
      break;
    default:
      break;
  }
  return Eigen::Vector3f(static_cast<float>(r), static_cast<float>(g), static_cast<float>(b)) * 255.0f;
}

// A uniform number in [0, 1) for one grid cell and one purpose.
double cell_uniform(std::uint64_t seed, const Eigen::Vector3i& cell, std::uint64_t purpose) {
  std::uint64_t h = Rng::derive(seed, purpose);
  for (int k = 0; k < 3; ++k)
    h = Rng::derive(h, static_cast<std::uint64_t>(static_cast<std::int64_t>(cell[k])));
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

}  // namespace

PrintPattern PrintPattern::from(const SurfacePrint& print) {
  Rng rng(print.seed);
  PrintPattern p;
  p.cells = Rng::derive(print.seed, 1);
  p.colours = 2 + static_cast<int>(rng.below(3));
  for (auto& colour : p.palette) {
    // Packaging inks: mostly saturated colours, some white and near-black.
    const double kind = rng.uniform();
    const double hue = rng.uniform(), saturation = rng.uniform(0.5, 1.0), value = rng.uniform(0.35, 1.0);
    if (kind < 0.15) {
      colour = Eigen::Vector3f::Constant(static_cast<float>(rng.uniform(225, 255)));
    } else if (kind < 0.3) {
      colour = Eigen::Vector3f::Constant(static_cast<float>(rng.uniform(10, 50)));
    } else {
      colour = from_hsv(hue, saturation, value);
    }
  }
  p.patch = static_cast<float>(rng.uniform(0.015, 0.05));
  p.coverage = static_cast<float>(rng.uniform(0.35, 0.85));
  p.lettering = static_cast<float>(rng.uniform(0.1, 0.5));
  p.line = static_cast<float>(rng.uniform(0.004, 0.009));
  for (int k = 0; k < 3; ++k) p.offset[k] = static_cast<float>(rng.uniform(0, p.patch));
  return p;
}

Eigen::Vector3f PrintPattern::colour_at(const Eigen::Vector3f& point, const Eigen::Vector3f& base) const {
  const Eigen::Vector3f q = (point + offset) / patch;
  const Eigen::Vector3i cell(static_cast<int>(std::floor(q.x())), static_cast<int>(std::floor(q.y())),
                             static_cast<int>(std::floor(q.z())));
  if (cell_uniform(cells, cell, 0) >= coverage) return base;
  const auto ink = static_cast<int>(cell_uniform(cells, cell, 1) * colours);
  const Eigen::Vector3f& colour = palette[std::clamp(ink, 0, colours - 1)];
  if (cell_uniform(cells, cell, 2) < lettering) {
    // Lines of lettering run horizontally (constant height): dark on light
    // ink, light on dark, every other line.
    const auto row = static_cast<long>(std::floor((point.z() + offset.z()) / line));
    if (row % 2 == 0)
      return colour.sum() > 3 * 128 ? Eigen::Vector3f::Constant(30) : Eigen::Vector3f::Constant(235);
  }
  return colour;
}

}  // namespace gopla::geometry
