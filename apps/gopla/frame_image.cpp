#include "frame_image.hpp"

#include <opencv2/imgproc.hpp>

namespace gopla::app {

cv::Mat frame_image_bgr(const Frame& f) {
  cv::Mat bgr;
  if (!f.rgb.empty() && f.rgb.channels == 3) {
    const cv::Mat rgb(f.rgb.height, f.rgb.width, CV_8UC3, const_cast<std::uint8_t*>(f.rgb.data.data()));
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    return bgr;
  }
  const cv::Mat depth(f.depth.height, f.depth.width, CV_16UC1,
                      const_cast<std::uint16_t*>(f.depth.data.data()));
  cv::Mat grey;
  depth.convertTo(grey, CV_8U, 255.0 / 3000.0);  // 0..3 m
  cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}

}  // namespace gopla::app
