#include "confusion_picture.hpp"
#include "text_drawing.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "gopla/evaluation/report.hpp"
#include "gopla/kernel/error.hpp"
#include "output_files.hpp"

namespace gopla::app {

namespace {

constexpr int kCell = 34, kLabel = 120, kHeader = 110, kTitle = 30, kMargin = 10;

const std::string kMissed = "(not found)";

cv::Mat panel(const std::string& name, const evaluation::RecognitionSummary& r) {
  std::vector<std::string> rows;
  std::set<std::string> predicted;
  for (const auto& [truth, row] : r.confusion) {
    rows.push_back(truth);
    for (const auto& [p, n] : row) predicted.insert(p.empty() ? kMissed : p);
  }
  // The true classes first, in the rows' order, then the other names, then the two non-names.
  std::vector<std::string> columns;
  for (const std::string& t : rows)
    if (predicted.count(t) != 0) columns.push_back(t);
  for (const std::string& p : predicted)
    if (std::find(columns.begin(), columns.end(), p) == columns.end() && p != "object" && p != kMissed)
      columns.push_back(p);
  for (const std::string& p : {std::string("object"), kMissed})
    if (predicted.count(p) != 0) columns.push_back(p);

  const int width = kMargin * 2 + kLabel + kCell * static_cast<int>(columns.size());
  const int height = kTitle + kHeader + kCell * static_cast<int>(rows.size()) + kMargin;
  cv::Mat img(height, std::max(width, 420), CV_8UC3, cv::Scalar(255, 255, 255));
  const std::string title = name + ": top-1 " + std::to_string(r.top1) + "/" + std::to_string(r.objects) +
                            ", top-3 " + std::to_string(r.top3) + "/" + std::to_string(r.objects);
  draw_text(img, title, {kMargin, 20}, 0.55, cv::Scalar(0, 0, 0), /*boxed=*/false);
  const int x0 = kMargin + kLabel, y0 = kTitle + kHeader;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    // Column names written upwards: draw on a small image and rotate it.
    cv::Mat text(kCell, kHeader, CV_8UC3, cv::Scalar(255, 255, 255));
    draw_text(text, columns[c].substr(0, 14), {2, kCell / 2 + 5}, 0.42, cv::Scalar(0, 0, 0), /*boxed=*/false);
    cv::Mat up;
    cv::rotate(text, up, cv::ROTATE_90_COUNTERCLOCKWISE);
    up.copyTo(img(cv::Rect(x0 + static_cast<int>(c) * kCell, kTitle, kCell, kHeader)));
  }
  for (std::size_t rIndex = 0; rIndex < rows.size(); ++rIndex) {
    const std::string& truth = rows[rIndex];
    const int y = y0 + static_cast<int>(rIndex) * kCell;
    draw_text(img, truth.substr(0, 14), {kMargin, y + kCell / 2 + 5}, 0.42, cv::Scalar(0, 0, 0),
              /*boxed=*/false);
    const auto& row = r.confusion.at(truth);
    std::size_t total = 0;
    for (const auto& [p, n] : row) total += n;
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const std::string key = columns[c] == kMissed ? std::string() : columns[c];
      const auto hit = row.find(key);
      const std::size_t n = hit == row.end() ? 0 : hit->second;
      const cv::Rect cell(x0 + static_cast<int>(c) * kCell, y, kCell, kCell);
      const double share = total == 0 ? 0.0 : static_cast<double>(n) / static_cast<double>(total);
      // Right answers in green, the others in red, darker with their share of the row.
      const bool right = columns[c] == truth;
      const double fade = 255.0 * (1.0 - 0.8 * share);
      cv::rectangle(img, cell, right ? cv::Scalar(fade, 255, fade) : cv::Scalar(fade, fade, 255), cv::FILLED);
      cv::rectangle(img, cell, cv::Scalar(200, 200, 200), 1);
      if (n > 0)
        draw_text(img, std::to_string(n), {cell.x + 6, cell.y + kCell / 2 + 5}, 0.45, cv::Scalar(0, 0, 0),
                  /*boxed=*/false);
    }
  }
  return img;
}

}  // namespace

std::size_t write_confusion_picture(const std::vector<evaluation::PipelineRun>& runs,
                                    const std::filesystem::path& file) {
  std::vector<cv::Mat> panels;
  for (const evaluation::PipelineRun& run : runs) {
    const evaluation::RecognitionSummary r = evaluation::recognition_of(run.outcomes, "real");
    if (r.objects > 0) panels.push_back(panel(run.name, r));
  }
  if (panels.empty()) return 0;
  int width = 0, height = 0;
  for (const cv::Mat& p : panels) width = std::max(width, p.cols), height += p.rows;
  cv::Mat sheet(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  int y = 0;
  for (const cv::Mat& p : panels) {
    p.copyTo(sheet(cv::Rect(0, y, p.cols, p.rows)));
    y += p.rows;
  }
  write_atomically(file, [&](const std::filesystem::path& temporary) {
    if (!cv::imwrite(temporary.string(), sheet)) throw Error(file.string() + ": cannot write the picture");
  });
  return panels.size();
}

}  // namespace gopla::app
