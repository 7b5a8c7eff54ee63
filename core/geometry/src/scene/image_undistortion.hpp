// Private: a distorted camera's images undone of their lens distortion
// (OpenCV's undistortion maps), so that the pinhole camera of camera.yaml
// holds for every pixel. Depth and instance ids are resampled by nearest
// neighbour, never blended across an object's edge.
#pragma once

#include <opencv2/core.hpp>

#include "scene/camera_file.hpp"

namespace gopla::geometry::detail {

enum class Interpolation { Nearest, Linear };

// The maps of one camera, computed once for all the images of a scene.
class Undistortion {
 public:
  explicit Undistortion(const CameraFile& camera);

  // `image` as the same camera without distortion; pixels that map outside
  // the image become 0 (invalid depth, no instance, black).
  [[nodiscard]] cv::Mat apply(const cv::Mat& image, Interpolation how) const;

 private:
  cv::Mat map_x_, map_y_;
};

}  // namespace gopla::geometry::detail
