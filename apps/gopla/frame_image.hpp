// A scene frame as a BGR picture to draw on: its RGB, or its depth in grey
// (0..3 m) for depth-only frames. Shared by the place and arrange reports.
#pragma once

#include <opencv2/core.hpp>

#include "gopla/types/scene.hpp"

namespace gopla::app {

[[nodiscard]] cv::Mat frame_image_bgr(const Frame& frame);

}  // namespace gopla::app
