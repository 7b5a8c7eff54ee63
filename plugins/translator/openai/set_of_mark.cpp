#include "set_of_mark.hpp"

#include <algorithm>
#include <array>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace gopla::plugins::openai {

RgbImage set_of_mark_image(const RgbImage& rgb, const Detections& detections, int max_side) {
  const cv::Mat view(rgb.height, rgb.width, CV_8UC3, const_cast<std::uint8_t*>(rgb.data.data()));
  const double scale = std::min(1.0, static_cast<double>(max_side) / std::max(rgb.width, rgb.height));
  cv::Mat image;
  if (scale < 1.0)
    cv::resize(view, image, cv::Size(), scale, scale, cv::INTER_AREA);
  else
    image = view.clone();
  // Saturated colours that stand out on tables; the id's label is white or black on the box colour.
  static const std::array<cv::Scalar, 8> palette{
      cv::Scalar(230, 25, 75),  cv::Scalar(60, 180, 75),  cv::Scalar(0, 130, 200),  cv::Scalar(245, 130, 48),
      cv::Scalar(145, 30, 180), cv::Scalar(70, 240, 240), cv::Scalar(240, 50, 230), cv::Scalar(255, 225, 25)};
  const int thickness = std::max(1, static_cast<int>(std::lround(2 * std::max(1.0, image.cols / 640.0))));
  const double font = 0.6 * std::max(1.0, image.cols / 640.0);
  for (std::size_t k = 0; k < detections.items.size(); ++k) {
    const Detection& d = detections.items[k];
    if (d.box.width <= 0 || d.box.height <= 0) continue;
    const cv::Scalar& colour = palette[k % palette.size()];
    const cv::Rect box(static_cast<int>(d.box.x * scale), static_cast<int>(d.box.y * scale),
                       std::max(1, static_cast<int>(d.box.width * scale)),
                       std::max(1, static_cast<int>(d.box.height * scale)));
    cv::rectangle(image, box, colour, thickness);
    const std::string label = std::to_string(d.id);
    int baseline = 0;
    const cv::Size text = cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, font, thickness, &baseline);
    // The label sits above the box's top-left corner, or inside it at the image's top edge.
    const int top = box.y - text.height - 2 * thickness >= 0 ? box.y - text.height - 2 * thickness : box.y;
    const cv::Rect tag(box.x, top, text.width + 2 * thickness, text.height + 2 * thickness);
    cv::rectangle(image, tag, colour, cv::FILLED);
    const double luma = 0.299 * colour[0] + 0.587 * colour[1] + 0.114 * colour[2];
    cv::putText(image, label, cv::Point(tag.x + thickness, tag.y + text.height + thickness / 2),
                cv::FONT_HERSHEY_SIMPLEX, font, luma > 150 ? cv::Scalar(0, 0, 0) : cv::Scalar(255, 255, 255),
                thickness, cv::LINE_AA);
  }
  RgbImage out(image.cols, image.rows, 3);
  for (int y = 0; y < image.rows; ++y)
    std::copy_n(image.ptr<std::uint8_t>(y), static_cast<std::size_t>(image.cols) * 3,
                out.data.data() + static_cast<std::size_t>(y) * image.cols * 3);
  return out;
}

}  // namespace gopla::plugins::openai
