#include "image_undistortion.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace gopla::geometry::detail {

cv::Mat undistort(const cv::Mat& image, const CameraFile& camera, Interpolation how) {
  const CameraIntrinsics& c = camera.camera;
  const cv::Matx33d K(c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1);
  const cv::Mat D(camera.distortion, true);
  cv::Mat map_x, map_y;
  cv::initUndistortRectifyMap(K, D, cv::noArray(), K, image.size(), CV_32FC1, map_x, map_y);
  cv::Mat out;
  cv::remap(image, out, map_x, map_y, how == Interpolation::Nearest ? cv::INTER_NEAREST : cv::INTER_LINEAR,
            cv::BORDER_CONSTANT, cv::Scalar::all(0));
  return out;
}

}  // namespace gopla::geometry::detail
