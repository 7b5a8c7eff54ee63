// Private: a distorted camera's images undone of their lens distortion
// (OpenCV's undistortion maps), so that the pinhole camera of camera.yaml
// holds for every pixel. Depth and instance ids are resampled by nearest
// neighbour, never blended across an object's edge.
#pragma once

#include <opencv2/core.hpp>

#include "camera_file.hpp"

namespace gopla::geometry::detail {

enum class Interpolation { Nearest, Linear };

// `image` as the same camera without distortion; pixels that map outside the
// image become 0 (invalid depth, no instance, black).
[[nodiscard]] cv::Mat undistort(const cv::Mat& image, const CameraFile& camera, Interpolation how);

}  // namespace gopla::geometry::detail
