// Depth image -> point cloud in the camera frame.
#pragma once

#include "gopla/types/scene.hpp"

namespace gopla::geometry {

// Every valid depth pixel (non-zero, finite, within [min_z, max_z] metres)
// becomes a point, with colour and instance id where the frame has them.
// `stride` > 1 takes every stride-th pixel in both directions.
[[nodiscard]] PointCloud backproject(const Frame& frame, int stride = 1, double min_z = 0.05,
                                     double max_z = 10.0);

}  // namespace gopla::geometry
