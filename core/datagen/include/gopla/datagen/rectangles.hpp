// Footprint rectangles of layout objects on the table (centre, half sizes,
// yaw) and their overlap test, for the data stages that drop objects at
// random free spots (random_clutter, density).
#pragma once

#include <array>

#include <Eigen/Core>

namespace gopla::datagen {

using RectCorners = std::array<Eigen::Vector2d, 4>;

// The four corners of a rectangle centred at `c` with half sizes `half`, turned by `yaw`.
[[nodiscard]] RectCorners rect_corners(const Eigen::Vector2d& c, const Eigen::Vector2d& half, double yaw);

// Separating-axis test of two rectangles grown by `gap`: true when they come
// closer than `gap` along every axis of either (a negative gap lets them
// overlap that deep).
[[nodiscard]] bool rects_overlap(const RectCorners& a, const RectCorners& b, double gap);

}  // namespace gopla::datagen
