// Colour names of RGB values: a small fixed palette chosen by hue, saturation
// and value, so that a shaded face keeps its name (only its value drops).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace gopla::detectors {

// The palette, in a fixed order: red, orange, yellow, green, blue, purple,
// pink, brown, black, white, grey.
[[nodiscard]] const std::vector<std::string>& colour_palette();

// The palette name of one RGB value.
[[nodiscard]] std::string colour_name(std::uint8_t r, std::uint8_t g, std::uint8_t b);

// The name most points carry (majority vote, not the mean colour: a mug with a
// white logo stays the mug's colour); empty when there are no points. Ties go
// to the earlier palette entry.
[[nodiscard]] std::string dominant_colour(const Eigen::Matrix<std::uint8_t, 3, Eigen::Dynamic>& rgb);

}  // namespace gopla::detectors
