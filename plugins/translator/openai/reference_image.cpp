#include "reference_image.hpp"

#include <algorithm>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "gopla/kernel/error.hpp"

namespace gopla::plugins::openai {

RgbImage load_reference_image(const std::filesystem::path& path, int max_side) {
  const std::filesystem::path file = std::filesystem::is_directory(path) ? path / "rgb.png" : path;
  cv::Mat bgr = cv::imread(file.string(), cv::IMREAD_COLOR);
  if (bgr.empty())
    throw InputError("openai: reference '" + path.string() +
                     "': not a readable image, nor a scene folder with rgb.png");
  const int longer = std::max(bgr.cols, bgr.rows);
  if (max_side > 0 && longer > max_side) {
    const double scale = static_cast<double>(max_side) / longer;
    cv::resize(bgr, bgr, cv::Size(), scale, scale, cv::INTER_AREA);
  }
  RgbImage out(bgr.cols, bgr.rows, 3);
  for (int v = 0; v < bgr.rows; ++v)
    for (int u = 0; u < bgr.cols; ++u) {
      const cv::Vec3b px = bgr.at<cv::Vec3b>(v, u);
      for (int c = 0; c < 3; ++c) out.at(u, v, c) = px[2 - c];
    }
  return out;
}

}  // namespace gopla::plugins::openai
