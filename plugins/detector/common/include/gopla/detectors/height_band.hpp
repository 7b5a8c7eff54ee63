// Which points of a scene detectors read as the support and which as objects:
// the band around the fitted plane is the support, points between min_height
// and max_height above it may be objects. Declared, read and checked once for
// every detector that segments the cloud itself (euclidean_clusters,
// http_open_vocab).
#pragma once

#include <string>

#include "gopla/kernel/param_binding.hpp"

namespace gopla::detectors {

struct HeightBand {
  double distance_threshold = 0.01;  // m: points this close to the plane are the support
  double min_height = 0.01;          // m: object points lie at least this high above the plane
  double max_height = 1.0;           // m: and at most this high
};

// The parameters distance_threshold, min_height and max_height, for a
// detector's options to include().
[[nodiscard]] const ParamBindings<HeightBand>& height_band_params();

// InputError naming `plugin` unless max_height exceeds min_height.
void check_height_band(const HeightBand& band, const std::string& plugin);

}  // namespace gopla::detectors
