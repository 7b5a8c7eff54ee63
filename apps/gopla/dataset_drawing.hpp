// Drawing helpers of the `gopla dataset show` sheet (OpenCV, BGR images):
// titled panels, colour maps with a scale bar, and stable colours per
// instance id; its text through text_drawing.hpp.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "text_drawing.hpp"

namespace gopla::app::sheet {

using app::draw_text;
using app::draw_text_centred;
using app::kFont;
using app::kTextScale;
using app::line_height;
using app::text_width;
using app::wrap_text;
inline constexpr double kTitleScale = 0.65;

// The same colour for an id on every run and machine (a hash, not a random draw):
// bright, well-separated hues.
[[nodiscard]] cv::Scalar instance_colour(int id);

// The colour of `value` in [lo, hi] under an OpenCV colour map (cv::COLORMAP_*); clamped.
[[nodiscard]] cv::Scalar map_colour(double value, double lo, double hi, int colormap);

// A vertical colour bar in `area` from `lo` (bottom) to `hi` (top), `ticks` labelled values, and a caption
// above.
void draw_colour_bar(cv::Mat& image, cv::Rect area, double lo, double hi, int colormap, int ticks,
                     const std::string& caption, const std::string& number_format = "{:.2f}");

// `content` scaled (keeping its aspect) and centred into a `size` canvas of background colour.
[[nodiscard]] cv::Mat fit_into(const cv::Mat& content, cv::Size size, const cv::Scalar& background);

// `content` under a title bar of height `title_height`.
[[nodiscard]] cv::Mat titled(const cv::Mat& content, const std::string& title, int title_height);

}  // namespace gopla::app::sheet
