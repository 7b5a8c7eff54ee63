#include "gopla/geometry/colour_names.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace gopla::geometry {

namespace {

enum Colour : std::uint8_t {
  Red,
  Orange,
  Yellow,
  Green,
  Blue,
  Purple,
  Pink,
  Brown,
  Black,
  White,
  Grey,
  Count
};

// Hue h in degrees [0, 360), saturation s and value v in [0, 1] (OpenCV's float HSV).
// Value only separates black/grey/white and the dark variants (brown, purple)
// whose hue they share with a light one; a shaded face keeps hue and saturation.
Colour classify(float h, float s, float v) {
  if (v < 0.2f) return Black;
  if (s < 0.25f) return v >= 0.55f ? White : Grey;  // sensors' white balance leaves a faint cast
  if (h < 15.0f || h >= 340.0f) return (s < 0.55f && v > 0.7f) ? Pink : Red;
  if (h < 45.0f) return (v < 0.6f || s < 0.5f) ? Brown : Orange;  // brown: dark or greyed orange (cardboard)
  if (h < 70.0f) return v < 0.45f ? Brown : Yellow;
  if (h < 165.0f) return Green;
  if (h < 255.0f) return Blue;
  if (h < 300.0f) return Purple;
  return v < 0.6f ? Purple : Pink;  // magenta: light is pink, dark is purple
}

// HSV of every column through OpenCV (RGB order, float so that hue is in degrees).
cv::Mat to_hsv(const Eigen::Matrix<std::uint8_t, 3, Eigen::Dynamic>& rgb) {
  // The matrix is column-major with 3 rows: its data is R G B R G B ..., one 1xN 3-channel row.
  const cv::Mat bytes(1, static_cast<int>(rgb.cols()), CV_8UC3, const_cast<std::uint8_t*>(rgb.data()));
  cv::Mat unit, hsv;
  bytes.convertTo(unit, CV_32FC3, 1.0 / 255.0);
  cv::cvtColor(unit, hsv, cv::COLOR_RGB2HSV);
  return hsv;
}

}  // namespace

const std::vector<std::string>& colour_palette() {
  static const std::vector<std::string> names{"red",  "orange", "yellow", "green", "blue", "purple",
                                              "pink", "brown",  "black",  "white", "grey"};
  return names;
}

std::string colour_name(std::uint8_t r, std::uint8_t g, std::uint8_t b, double white_level) {
  Eigen::Matrix<std::uint8_t, 3, Eigen::Dynamic> one(3, 1);
  one << r, g, b;
  return dominant_colour(one, white_level);
}

std::string dominant_colour(const Eigen::Matrix<std::uint8_t, 3, Eigen::Dynamic>& rgb, double white_level) {
  if (rgb.cols() == 0) return {};
  const cv::Mat hsv = to_hsv(rgb);
  const auto gain = static_cast<float>(1.0 / std::clamp(white_level, 0.01, 1.0));
  std::array<long, Count> votes{};
  const auto* px = hsv.ptr<cv::Vec3f>(0);
  for (int i = 0; i < hsv.cols; ++i) ++votes[classify(px[i][0], px[i][1], std::min(1.0f, px[i][2] * gain))];
  std::size_t best = 0;
  for (std::size_t c = 1; c < votes.size(); ++c) {
    if (votes[c] > votes[best]) best = c;
  }
  return colour_palette()[best];
}

namespace {

// The first bin below which more than `share` of the `n` counted samples
// lie; the last bin when none is.
template <std::size_t Bins>
std::size_t percentile_bin(const std::array<std::size_t, Bins>& histogram, std::size_t n, double share) {
  const auto target = static_cast<std::size_t>(share * static_cast<double>(n));
  std::size_t seen = 0;
  for (std::size_t v = 0; v < Bins; ++v) {
    seen += histogram[v];
    if (seen > target) return v;
  }
  return Bins - 1;
}

}  // namespace

double white_level(const std::vector<std::uint8_t>& rgb) {
  const std::size_t n = rgb.size() / 3;
  if (n == 0) return 1.0;
  std::array<std::size_t, 256> histogram{};
  for (std::size_t i = 0; i < n; ++i) ++histogram[std::max({rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]})];
  return std::clamp(static_cast<double>(percentile_bin(histogram, n, 0.98)) / 255.0, 0.25, 1.0);
}

LightBalance light_balance(const std::vector<std::uint8_t>& rgb) {
  LightBalance out;
  const std::size_t n = rgb.size() / 3;
  if (n == 0) return out;
  auto sum = [&](std::size_t i) { return std::size_t{rgb[3 * i]} + rgb[3 * i + 1] + rgb[3 * i + 2]; };
  auto clipped = [&](std::size_t i) { return std::max({rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]}) >= 250; };
  std::array<std::size_t, 766> histogram{};
  std::size_t usable = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (clipped(i)) continue;
    ++histogram[sum(i)];
    ++usable;
  }
  if (usable == 0) return out;
  const std::size_t threshold = percentile_bin(histogram, usable, 0.98);
  Eigen::Vector3d light = Eigen::Vector3d::Zero();
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (clipped(i) || sum(i) < threshold) continue;
    light += Eigen::Vector3d(rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]);
    ++count;
  }
  if (count == 0 || light.minCoeff() <= 0) return out;
  light /= light.maxCoeff();
  const double tolerance = 0.03;
  const bool warm = light[0] + tolerance >= light[1] && light[1] + tolerance >= light[2];
  const bool cool = light[2] + tolerance >= light[1] && light[1] + tolerance >= light[0];
  if (light.minCoeff() < 0.5 || !(warm || cool)) return out;
  // Half-way (the square root of the full gains): the brightest pixels may
  // be a cream object under white light as well as a white one under a warm
  // light; halving the correction did best on rendered desks (80.3 % of
  // objects named right, against 78.5 % for the full one and 77.5 % for
  // none; geometry.mesh.ColourLighting).
  for (int c = 0; c < 3; ++c) out.gain[c] = static_cast<float>(std::sqrt(1.0 / light[c]));
  return out;
}

std::string dominant_colour(const Eigen::Matrix<std::uint8_t, 3, Eigen::Dynamic>& rgb, double white_level,
                            const LightBalance& light) {
  Eigen::Matrix<std::uint8_t, 3, Eigen::Dynamic> balanced(3, rgb.cols());
  for (Eigen::Index i = 0; i < rgb.cols(); ++i)
    for (int c = 0; c < 3; ++c)
      balanced(c, i) = static_cast<std::uint8_t>(
          std::min(255.0f, std::round(static_cast<float>(rgb(c, i)) * light.gain[c])));
  return dominant_colour(balanced, white_level);
}

}  // namespace gopla::geometry
