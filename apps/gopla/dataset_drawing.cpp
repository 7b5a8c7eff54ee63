// Drawing helpers of the data-set sheet.
#include "dataset_drawing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <sstream>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

namespace gopla::app::sheet {

cv::Scalar instance_colour(int id) {
  // Golden-ratio steps of hue from a hashed start: neighbouring ids differ clearly.
  std::uint32_t h = static_cast<std::uint32_t>(id) * 2654435761u;
  h ^= h >> 15;
  const double hue = std::fmod(static_cast<double>(id) * 0.618033988749895 + (h % 1000) / 7000.0, 1.0);
  const double saturation = 0.55 + 0.35 * ((h >> 10) % 100) / 100.0;
  const double value = 0.75 + 0.25 * ((h >> 20) % 100) / 100.0;
  cv::Mat hsv(1, 1, CV_8UC3,
              cv::Scalar(hue * 180.0, saturation * 255.0, value * 255.0));  // OpenCV hue is 0..180
  cv::Mat bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  const cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
  return {static_cast<double>(c[0]), static_cast<double>(c[1]), static_cast<double>(c[2])};
}

cv::Scalar map_colour(double value, double lo, double hi, int colormap) {
  // The 256 colours of each map, made once: applyColorMap per value is slow.
  static std::map<int, cv::Mat> tables;
  auto it = tables.find(colormap);
  if (it == tables.end()) {
    cv::Mat ramp(1, 256, CV_8UC1);
    for (int k = 0; k < 256; ++k) ramp.at<std::uint8_t>(0, k) = static_cast<std::uint8_t>(k);
    cv::Mat colours;
    cv::applyColorMap(ramp, colours, colormap);
    it = tables.emplace(colormap, colours).first;
  }
  const double t = hi > lo ? std::clamp((value - lo) / (hi - lo), 0.0, 1.0) : 0.0;
  const cv::Vec3b p = it->second.at<cv::Vec3b>(0, static_cast<int>(std::lround(t * 255.0)));
  return {static_cast<double>(p[0]), static_cast<double>(p[1]), static_cast<double>(p[2])};
}

void draw_colour_bar(cv::Mat& image, cv::Rect area, double lo, double hi, int colormap, int ticks,
                     const std::string& caption, const std::string& number_format) {
  const int bar_width = std::min(18, area.width);
  for (int y = 0; y < area.height; ++y) {
    const double t = area.height > 1 ? 1.0 - static_cast<double>(y) / (area.height - 1) : 0.0;
    cv::line(image, {area.x, area.y + y}, {area.x + bar_width - 1, area.y + y},
             map_colour(t, 0, 1, colormap));
  }
  cv::rectangle(image, cv::Rect(area.x, area.y, bar_width, area.height), cv::Scalar(230, 230, 230), 1);
  for (int k = 0; k < ticks; ++k) {
    const double t = ticks > 1 ? static_cast<double>(k) / (ticks - 1) : 0.0;
    const int y = area.y + static_cast<int>(std::lround((1.0 - t) * (area.height - 1)));
    cv::line(image, {area.x + bar_width, y}, {area.x + bar_width + 4, y}, cv::Scalar(230, 230, 230), 1);
    const std::string label = fmt::format(fmt::runtime(number_format), lo + t * (hi - lo));
    draw_text(image, label, {area.x + bar_width + 7, y + 5}, 0.45, cv::Scalar(240, 240, 240), false);
  }
  draw_text(image, caption, {area.x - 4, area.y - 10}, 0.45, cv::Scalar(240, 240, 240), false);
}

cv::Mat fit_into(const cv::Mat& content, cv::Size size, const cv::Scalar& background) {
  cv::Mat canvas(size, CV_8UC3, background);
  if (content.empty()) return canvas;
  const double scale = std::min(static_cast<double>(size.width) / content.cols,
                                static_cast<double>(size.height) / content.rows);
  cv::Mat resized;
  const cv::Size target(std::max(1, static_cast<int>(std::lround(content.cols * scale))),
                        std::max(1, static_cast<int>(std::lround(content.rows * scale))));
  if (target == content.size()) {
    resized = content;
  } else {
    cv::resize(content, resized, target, 0, 0, scale < 1 ? cv::INTER_AREA : cv::INTER_NEAREST);
  }
  resized.copyTo(canvas(cv::Rect((size.width - target.width) / 2, (size.height - target.height) / 2,
                                 target.width, target.height)));
  return canvas;
}

cv::Mat titled(const cv::Mat& content, const std::string& title, int title_height) {
  cv::Mat out(content.rows + title_height, content.cols, CV_8UC3, cv::Scalar(55, 48, 40));
  content.copyTo(out(cv::Rect(0, title_height, content.cols, content.rows)));
  // A long title is set smaller rather than cut off.
  double scale = kTitleScale;
  while (scale > 0.4 && text_width(title, scale) > content.cols - 20) scale -= 0.05;
  int base = 0;
  const cv::Size size = cv::getTextSize(title, kFont, scale, 1, &base);
  cv::putText(out, title, {10, (title_height + size.height) / 2}, kFont, scale, cv::Scalar(255, 255, 255), 1,
              cv::LINE_AA);
  return out;
}

}  // namespace gopla::app::sheet
