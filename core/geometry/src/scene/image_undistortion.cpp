#include "scene/image_undistortion.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace gopla::geometry::detail {

Undistortion::Undistortion(const CameraFile& camera) {
  const CameraIntrinsics& c = camera.camera;
  const cv::Matx33d K(c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1);
  const cv::Mat D(camera.distortion, true);
  cv::initUndistortRectifyMap(K, D, cv::noArray(), K, cv::Size(c.width, c.height), CV_32FC1, map_x_, map_y_);
}

cv::Mat Undistortion::apply(const cv::Mat& image, Interpolation how) const {
  cv::Mat out;
  cv::remap(image, out, map_x_, map_y_, how == Interpolation::Nearest ? cv::INTER_NEAREST : cv::INTER_LINEAR,
            cv::BORDER_CONSTANT, cv::Scalar::all(0));
  return out;
}

}  // namespace gopla::geometry::detail
