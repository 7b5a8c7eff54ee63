// Text on the command's pictures (OpenCV, BGR images): one font and three
// looks, for the place and arrange reports, the bench gallery, the data-set
// sheets, the confusion matrix and the training curves.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace gopla::app {

inline constexpr int kFont = 0;  // cv::FONT_HERSHEY_SIMPLEX: clean at small sizes
inline constexpr double kTextScale = 0.5;

// Text whose baseline starts at `origin`, on a filled dark box when `boxed` (readable on any image).
void draw_text(cv::Mat& image, const std::string& text, cv::Point origin, double scale = kTextScale,
               const cv::Scalar& colour = cv::Scalar(255, 255, 255), bool boxed = true, int thickness = 1);

// Text with a dark outline (readable on any image without hiding it behind a box).
void draw_outlined_text(cv::Mat& image, const std::string& text, cv::Point origin, double scale = kTextScale,
                        const cv::Scalar& colour = cv::Scalar(255, 255, 255));

// draw_text (boxed) centred on `centre`, kept inside the image.
void draw_text_centred(cv::Mat& image, const std::string& text, cv::Point centre, double scale = kTextScale,
                       const cv::Scalar& colour = cv::Scalar(255, 255, 255));

[[nodiscard]] int text_width(const std::string& text, double scale = kTextScale, int thickness = 1);
[[nodiscard]] int line_height(double scale = kTextScale);

// `text` broken at spaces into lines no wider than `width` pixels (a longer word stays whole).
[[nodiscard]] std::vector<std::string> wrap_text(const std::string& text, int width,
                                                 double scale = kTextScale);

}  // namespace gopla::app
