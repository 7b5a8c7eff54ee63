// Colour names of RGB values: a small fixed palette chosen by hue, saturation
// and value, so that a shaded face keeps its name (only its value drops).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace gopla::geometry {

// The palette, in a fixed order: red, orange, yellow, green, blue, purple,
// pink, brown, black, white, grey.
[[nodiscard]] const std::vector<std::string>& colour_palette();

// The palette name of one RGB value. `white_level` (0, 1] is the value a white
// surface has in this image: values are divided by it before naming, so that
// an under-exposed frame's white mug is still white (1 = a well-exposed image).
[[nodiscard]] std::string colour_name(std::uint8_t r, std::uint8_t g, std::uint8_t b,
                                      double white_level = 1.0);

// The name most points carry (majority vote, not the mean colour: a mug with a
// white logo stays the mug's colour); empty when there are no points. Ties go
// to the earlier palette entry.
[[nodiscard]] std::string dominant_colour(const Eigen::Matrix<std::uint8_t, 3, Eigen::Dynamic>& rgb,
                                          double white_level = 1.0);

// The white level of an image: the 98th percentile of its pixels' value
// (max of R, G, B) over 255, kept within [0.25, 1]; 1 for no pixels.
[[nodiscard]] double white_level(const std::vector<std::uint8_t>& rgb_interleaved);

}  // namespace gopla::geometry
