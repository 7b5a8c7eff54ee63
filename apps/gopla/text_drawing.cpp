#include "text_drawing.hpp"

#include <algorithm>
#include <sstream>

#include <opencv2/imgproc.hpp>

namespace gopla::app {

int text_width(const std::string& text, double scale, int thickness) {
  int base = 0;
  return cv::getTextSize(text, kFont, scale, thickness, &base).width;
}

int line_height(double scale) {
  int base = 0;
  return cv::getTextSize("Ag", kFont, scale, 1, &base).height + base + 6;
}

void draw_text(cv::Mat& image, const std::string& text, cv::Point origin, double scale,
               const cv::Scalar& colour, bool boxed, int thickness) {
  if (boxed) {
    int base = 0;
    const cv::Size size = cv::getTextSize(text, kFont, scale, thickness, &base);
    cv::rectangle(image, origin + cv::Point(-2, base + 1),
                  origin + cv::Point(size.width + 2, -size.height - 3), cv::Scalar(20, 20, 20), cv::FILLED);
  }
  cv::putText(image, text, origin, kFont, scale, colour, thickness, cv::LINE_AA);
}

void draw_outlined_text(cv::Mat& image, const std::string& text, cv::Point origin, double scale,
                        const cv::Scalar& colour) {
  cv::putText(image, text, origin, kFont, scale, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  cv::putText(image, text, origin, kFont, scale, colour, 1, cv::LINE_AA);
}

void draw_text_centred(cv::Mat& image, const std::string& text, cv::Point centre, double scale,
                       const cv::Scalar& colour) {
  int base = 0;
  const cv::Size size = cv::getTextSize(text, kFont, scale, 1, &base);
  cv::Point origin(centre.x - size.width / 2, centre.y + size.height / 2);
  // Kept inside the image: a label of an object at the border stays readable.
  origin.x = std::clamp(origin.x, 3, std::max(3, image.cols - size.width - 3));
  origin.y = std::clamp(origin.y, size.height + 4, std::max(size.height + 4, image.rows - base - 2));
  draw_text(image, text, origin, scale, colour, true);
}

std::vector<std::string> wrap_text(const std::string& text, int width, double scale) {
  std::vector<std::string> lines;
  std::istringstream words(text);
  std::string word, line;
  while (words >> word) {
    const std::string candidate = line.empty() ? word : line + " " + word;
    if (!line.empty() && text_width(candidate, scale) > width) {
      lines.push_back(line);
      line = word;
    } else {
      line = candidate;
    }
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

}  // namespace gopla::app
