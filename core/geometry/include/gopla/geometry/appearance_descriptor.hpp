// A fixed-length description of one object's colours, the recogniser's
// second input beside the shape descriptor (shape_descriptor.hpp): whether
// the surface is plain or printed, from statistics that shading and the
// light's strength leave alone. Chromaticity (each channel over R + G + B)
// does not change when a plain face turns from the light, so its spread over
// an object is the spread of its inks; intensity is taken relative to the
// object's own median, so an under-exposed frame reads like a bright one.
//
// Entries (pixels darker than 8 % of the object's bright end left out of the
// chromaticity, where the sensor's noise is most of the value):
//   0-1  chromaticity distance from the object's median, median and 80th percentile
//   2    share of pixels farther than 0.06 from it (a second ink)
//   3    share farther than 0.15 (a strongly different ink)
//   4    intensity spread: (I80 - I20) / I50
//   5    share of pixels whose intensity is off the median by more than a third
//   6    share of dark pixels (under a quarter of the bright end: lettering)
//   7    median saturation ((max - min) / max of R, G, B)
#pragma once

#include <vector>

#include "gopla/geometry/footprint.hpp"  // RgbPoints, instance_colours

namespace gopla::geometry {

inline constexpr int kAppearanceDescriptorSize = 8;

// Throws InputError for fewer than 10 pixels.
[[nodiscard]] std::vector<float> appearance_descriptor(const RgbPoints& rgb);

}  // namespace gopla::geometry
