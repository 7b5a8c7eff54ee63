// Drawing helpers of the `gopla dataset show` sheet (OpenCV, BGR images):
// titled panels, legible boxed text, wrapped lines, colour maps with a scale
// bar, and stable colours per instance id.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace gopla::app::sheet {

inline constexpr int kFont = 0;  // cv::FONT_HERSHEY_SIMPLEX: clean at small sizes
inline constexpr double kTextScale = 0.5;
inline constexpr double kTitleScale = 0.65;

// The same colour for an id on every run and machine (a hash, not a random draw):
// bright, well-separated hues.
[[nodiscard]] cv::Scalar instance_colour(int id);

// The colour of `value` in [lo, hi] under an OpenCV colour map (cv::COLORMAP_*); clamped.
[[nodiscard]] cv::Scalar map_colour(double value, double lo, double hi, int colormap);

// Text whose baseline starts at `origin`, on a filled dark box when `boxed` (readable on any image).
void draw_text(cv::Mat& image, const std::string& text, cv::Point origin, double scale = kTextScale,
               const cv::Scalar& colour = cv::Scalar(255, 255, 255), bool boxed = true, int thickness = 1);

// The same, centred on `centre`.
void draw_text_centred(cv::Mat& image, const std::string& text, cv::Point centre, double scale = kTextScale,
                       const cv::Scalar& colour = cv::Scalar(255, 255, 255));

[[nodiscard]] int text_width(const std::string& text, double scale = kTextScale, int thickness = 1);
[[nodiscard]] int line_height(double scale = kTextScale);

// `text` broken at spaces into lines no wider than `width` pixels (a longer word stays whole).
[[nodiscard]] std::vector<std::string> wrap_text(const std::string& text, int width,
                                                 double scale = kTextScale);

// A vertical colour bar in `area` from `lo` (bottom) to `hi` (top), `ticks` labelled values, and a caption
// above.
void draw_colour_bar(cv::Mat& image, cv::Rect area, double lo, double hi, int colormap, int ticks,
                     const std::string& caption, const std::string& number_format = "{:.2f}");

// `content` scaled (keeping its aspect) and centred into a `size` canvas of background colour.
[[nodiscard]] cv::Mat fit_into(const cv::Mat& content, cv::Size size, const cv::Scalar& background);

// `content` under a title bar of height `title_height`.
[[nodiscard]] cv::Mat titled(const cv::Mat& content, const std::string& title, int title_height);

}  // namespace gopla::app::sheet
