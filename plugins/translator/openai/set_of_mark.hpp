// The set-of-mark picture the model reads: the scene's RGB with each
// detection's box and id drawn on it (OpenCV).
#pragma once

#include "gopla/types/detections.hpp"
#include "gopla/types/image.hpp"

namespace gopla::plugins::openai {

// `rgb` scaled so that its longer side is at most `max_side`, with every
// detection's box and id. Detections without a box are left out.
[[nodiscard]] RgbImage set_of_mark_image(const RgbImage& rgb, const Detections& detections, int max_side);

}  // namespace gopla::plugins::openai
