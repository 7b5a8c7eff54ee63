// Colour names of RGB values: a small fixed palette chosen by hue, saturation
// and value, so that a shaded face keeps its name (only its value drops),
// after the frame's exposure (white_level) and, where the frame's brightest
// pixels look like a light, half of the light's colour (light_balance).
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

// The light's colour, as per-channel gains (each >= 1, the largest 1) that
// take it half-way to white; applied to the pixels before naming (von Kries).
struct LightBalance {
  Eigen::Vector3f gain{1.0f, 1.0f, 1.0f};
};

// The light's colour from an image's brightest pixels (Joze et al., "The
// role of bright pixels in illumination estimation", CIC 2012): the mean of
// the top 2 % by R + G + B, clipped pixels left out. Trusted only when it
// looks like a light: within saturation 0.5 and ordered as a warm (R >= G >=
// B) or a cool (B >= G >= R) light is; a bright yellow box is not one. Else,
// and for no pixels, no correction. The gains correct half of the cast (the
// square root of the full gains): the brightest pixels may be a cream
// object under white light as well as a white one under a warm light.
[[nodiscard]] LightBalance light_balance(const std::vector<std::uint8_t>& rgb_interleaved);

// dominant_colour of the pixels after the light's balance.
[[nodiscard]] std::string dominant_colour(const Eigen::Matrix<std::uint8_t, 3, Eigen::Dynamic>& rgb,
                                          double white_level, const LightBalance& light);

// The white level of an image: the 98th percentile of its pixels' value
// (max of R, G, B) over 255, kept within [0.25, 1]; 1 for no pixels.
[[nodiscard]] double white_level(const std::vector<std::uint8_t>& rgb_interleaved);

}  // namespace gopla::geometry
