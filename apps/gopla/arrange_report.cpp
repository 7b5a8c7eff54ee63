#include "arrange_report.hpp"
#include "text_drawing.hpp"

#include "output_files.hpp"

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "frame_image.hpp"

namespace gopla::app {

namespace {

// Distinct, bright outline colours (BGR), one per step.
cv::Scalar step_colour(std::size_t k) {
  static const std::vector<cv::Scalar> palette = {{0, 200, 255}, {255, 120, 0}, {60, 220, 60}, {220, 60, 220},
                                                  {0, 80, 255},  {255, 220, 0}, {180, 0, 120}, {0, 255, 180}};
  return palette[k % palette.size()];
}

void label(cv::Mat& img, const std::string& text, cv::Point at, const cv::Scalar& colour,
           double scale = 0.5) {
  draw_outlined_text(img, text, at, scale, colour);
}

}  // namespace

void write_arrangement_image(const ArrangeResult& result, const std::filesystem::path& file) {
  const Frame& f = result.scene.frame;
  cv::Mat img = frame_image_bgr(f);
  const bool has_instances = f.instances.width == img.cols && f.instances.height == img.rows;
  for (std::size_t k = 0; k < result.steps.size(); ++k) {
    const ArrangedStep& s = result.steps[k];
    if (!s.placed() || !has_instances) continue;
    cv::Mat ids(f.instances.height, f.instances.width, CV_16UC1,
                const_cast<std::uint16_t*>(f.instances.data.data()));
    cv::Mat mask = ids == s.instance_id;
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    cv::drawContours(img, contours, -1, step_colour(k), 2, cv::LINE_AA);
    const cv::Moments m = cv::moments(mask, true);
    if (m.m00 > 0) {
      const cv::Point centre(static_cast<int>(m.m10 / m.m00) - 5, static_cast<int>(m.m01 / m.m00) + 6);
      label(img, std::to_string(k + 1), centre, step_colour(k), 0.6);
    }
  }
  int y = 20;
  for (std::size_t k = 0; k < result.steps.size(); ++k) {
    const ArrangedStep& s = result.steps[k];
    const std::string text =
        std::to_string(k + 1) + " " + s.step.id + (s.placed() ? "" : " - not placed: " + s.result.reason);
    label(img, text, {10, y}, s.placed() ? step_colour(k) : cv::Scalar(80, 80, 255));
    y += 20;
  }
  for (const ArrangeStep& s : result.skipped) {
    label(img, "- " + s.id + " - skipped", {10, y}, {160, 160, 160});
    y += 20;
  }
  write_atomically(file, [&](const std::filesystem::path& temporary) {
    if (!cv::imwrite(temporary.string(), img)) throw Error(file.string() + ": cannot write the image");
  });
}

void print_arrangement_summary(const ArrangeResult& result) {
  std::cerr << "arrangement " << result.source << ": " << result.placed_count() << " of "
            << result.steps.size() + result.skipped.size() << " placed\n";
  for (std::size_t k = 0; k < result.steps.size(); ++k) {
    const ArrangedStep& s = result.steps[k];
    char line[256];
    if (s.placed()) {
      std::snprintf(line, sizeof line, "  %zu %s: placed at x=%.3f y=%.3f yaw=%.3f (instance %d, %.0f ms)",
                    k + 1, s.step.id.c_str(), s.x, s.y, s.yaw, s.instance_id,
                    s.result.run.total_milliseconds);
    } else {
      std::snprintf(line, sizeof line, "  %zu %s: not placed: %s", k + 1, s.step.id.c_str(),
                    s.result.reason.c_str());
    }
    std::cerr << line << (s.placed() || s.result.note.empty() ? "" : " (" + s.result.note + ")") << "\n";
  }
  for (const ArrangeStep& s : result.skipped) std::cerr << "  - " << s.id << ": skipped\n";
}

}  // namespace gopla::app
