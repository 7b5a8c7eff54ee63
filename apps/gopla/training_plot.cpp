#include "training_plot.hpp"
#include "text_drawing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "gopla/kernel/error.hpp"

namespace gopla::app {
namespace {

namespace fs = std::filesystem;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Curves {
  std::vector<double> epoch, train, val;
};

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    out.push_back(
        trimmed(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

std::string where(const fs::path& csv, int line) {
  return csv.string() + ":" + std::to_string(line) + ": ";
}

// A number, or NaN for an empty field when `may_be_missing` (no validation split: no val loss).
double number_of(const std::string& field, bool may_be_missing, const fs::path& csv, int line,
                 const std::string& column) {
  if (field.empty() && may_be_missing) return kNaN;
  char* end = nullptr;
  const double v = std::strtod(field.c_str(), &end);
  if (field.empty() || end != field.c_str() + field.size())
    throw InputError(where(csv, line) + "'" + field + "' is not a number (column " + column + ")");
  if (!may_be_missing && !std::isfinite(v))
    throw InputError(where(csv, line) + "'" + field + "' is not a finite number (column " + column + ")");
  return v;
}

Curves read_log(const fs::path& csv) {
  std::ifstream in(csv);
  if (!in) throw InputError(csv.string() + ": cannot read the training log");
  std::string line;
  if (!std::getline(in, line)) throw InputError(where(csv, 1) + "empty training log (no header)");
  const std::vector<std::string> header = fields_of(line);
  auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end())
      throw InputError(where(csv, 1) + "the header has no column '" + name +
                       "' (expected epoch,train_loss,val_loss,lr,seconds,samples_per_second)");
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t epoch = column("epoch"), train = column("train_loss"), val = column("val_loss");
  Curves curves;
  for (int number = 2; std::getline(in, line); ++number) {
    if (trimmed(line).empty()) continue;
    const std::vector<std::string> f = fields_of(line);
    if (f.size() != header.size())
      throw InputError(where(csv, number) + std::to_string(f.size()) + " fields, the header has " +
                       std::to_string(header.size()));
    curves.epoch.push_back(number_of(f[epoch], false, csv, number, "epoch"));
    curves.train.push_back(number_of(f[train], true, csv, number, "train_loss"));
    curves.val.push_back(number_of(f[val], true, csv, number, "val_loss"));
  }
  return curves;
}

// 1, 2 or 5 times a power of ten, near `rough`.
double nice_step(double rough) {
  const double power = std::pow(10.0, std::floor(std::log10(rough)));
  const double m = rough / power;
  return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * power;
}

std::string tick_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", std::abs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

// The y axis: linear, or logarithmic when the losses span more than a decade.
struct Axis {
  double lo = 0, hi = 1;
  bool log = false;
  std::vector<double> ticks;  // in data units

  [[nodiscard]] double fraction(double v) const {
    return log ? (std::log10(v) - lo) / (hi - lo) : (v - lo) / (hi - lo);
  }
};

Axis y_axis(const Curves& c) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto* values : {&c.train, &c.val})
    for (double v : *values)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  Axis axis;
  if (!(lo <= hi)) {  // no finite loss yet
    axis.ticks = {0, 0.5, 1};
    return axis;
  }
  if (lo > 0 && hi / lo >= 10) {
    axis.log = true;
    axis.lo = std::floor(std::log10(lo));
    axis.hi = std::ceil(std::log10(hi));
    for (double k = axis.lo; k <= axis.hi + 1e-9; ++k) axis.ticks.push_back(std::pow(10.0, k));
    return axis;
  }
  if (hi - lo < 1e-12) {  // one value, or a flat curve
    const double pad = std::max(std::abs(hi) * 0.1, 1e-3);
    lo -= pad, hi += pad;
  }
  const double step = nice_step((hi - lo) / 5);
  axis.lo = std::floor(lo / step) * step;
  axis.hi = std::ceil(hi / step) * step;
  for (double t = axis.lo; t <= axis.hi + step * 1e-6; t += step) axis.ticks.push_back(t);
  return axis;
}

void put_text(cv::Mat& img, const std::string& text, cv::Point at, double scale, const cv::Scalar& colour,
              int thickness = 1) {
  draw_text(img, text, at, scale, colour, /*boxed=*/false, thickness);
}

cv::Size text_size(const std::string& text, double scale, int thickness = 1) {
  int base = 0;
  return cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, thickness, &base);
}

// Text turned a quarter left, centred on `centre` (OpenCV draws only horizontal text).
void put_vertical_text(cv::Mat& img, const std::string& text, cv::Point centre, double scale,
                       const cv::Scalar& colour) {
  const cv::Size size = text_size(text, scale);
  cv::Mat strip(size.height + 8, size.width + 4, img.type(), cv::Scalar(255, 255, 255));
  put_text(strip, text, {2, size.height + 2}, scale, colour);
  cv::rotate(strip, strip, cv::ROTATE_90_COUNTERCLOCKWISE);
  const cv::Rect at(centre.x - strip.cols / 2, centre.y - strip.rows / 2, strip.cols, strip.rows);
  const cv::Rect clipped = at & cv::Rect(0, 0, img.cols, img.rows);
  strip(cv::Rect(clipped.x - at.x, clipped.y - at.y, clipped.width, clipped.height)).copyTo(img(clipped));
}

cv::Mat draw(const Curves& c, const std::string& title) {
  const cv::Scalar white(255, 255, 255), black(0, 0, 0), grid(225, 225, 225), grey(90, 90, 90);
  const cv::Scalar train_colour(190, 110, 30), val_colour(20, 120, 240);  // BGR: blue, orange
  cv::Mat img(540, 900, CV_8UC3, white);
  const cv::Rect plot(90, 50, img.cols - 90 - 30, img.rows - 50 - 65);

  double x_lo = 0, x_hi = 1;
  if (!c.epoch.empty()) {
    x_lo = *std::min_element(c.epoch.begin(), c.epoch.end());
    x_hi = *std::max_element(c.epoch.begin(), c.epoch.end());
  }
  if (x_hi - x_lo < 1) x_lo -= 1, x_hi += 1;  // one row: a visible range around it
  const Axis y = y_axis(c);
  // Data inside an inset of the frame: no point sits on a border line.
  const cv::Rect inner(plot.x + 12, plot.y + 12, plot.width - 24, plot.height - 24);
  auto px = [&](double e) {
    return inner.x + static_cast<int>(std::lround((e - x_lo) / (x_hi - x_lo) * inner.width));
  };
  auto py = [&](double v) {
    return inner.y + inner.height - static_cast<int>(std::lround(y.fraction(v) * inner.height));
  };

  for (double t : y.ticks) {
    const int row = py(t);
    cv::line(img, {plot.x, row}, {plot.x + plot.width, row}, grid, 1);
    const std::string label = tick_text(t);
    const cv::Size s = text_size(label, 0.45);
    put_text(img, label, {plot.x - 8 - s.width, row + s.height / 2}, 0.45, grey);
  }
  const double x_step = std::max(1.0, nice_step((x_hi - x_lo) / 8));
  for (double e = std::ceil(x_lo / x_step) * x_step; e <= x_hi + 1e-9; e += x_step) {
    const int col = px(e);
    cv::line(img, {col, plot.y}, {col, plot.y + plot.height}, grid, 1);
    const std::string label = tick_text(e);
    const cv::Size s = text_size(label, 0.45);
    put_text(img, label, {col - s.width / 2, plot.y + plot.height + 8 + s.height}, 0.45, grey);
  }
  cv::rectangle(img, plot, grey, 1);

  auto curve = [&](const std::vector<double>& values, const cv::Scalar& colour) {
    std::vector<cv::Point> run;  // consecutive finite points, one polyline each
    auto flush = [&] {
      if (run.size() > 1) cv::polylines(img, run, false, colour, 2, cv::LINE_AA);
      run.clear();
    };
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (!std::isfinite(values[i]) || (y.log && values[i] <= 0)) {
        flush();
        continue;
      }
      const cv::Point p(px(c.epoch[i]), py(values[i]));
      run.push_back(p);
      cv::circle(img, p, 3, colour, cv::FILLED, cv::LINE_AA);
    }
    flush();
  };
  curve(c.train, train_colour);
  curve(c.val, val_colour);

  // The epoch whose checkpoint is kept: the lowest validation loss.
  std::size_t best = c.val.size();
  for (std::size_t i = 0; i < c.val.size(); ++i)
    if (std::isfinite(c.val[i]) && (best == c.val.size() || c.val[i] < c.val[best])) best = i;
  std::string best_text;
  if (best < c.val.size() && !(y.log && c.val[best] <= 0)) {
    cv::circle(img, {px(c.epoch[best]), py(c.val[best])}, 8, val_colour, 2, cv::LINE_AA);
    char text[64];
    std::snprintf(text, sizeof text, "best %.4g (epoch %g)", c.val[best], c.epoch[best]);
    best_text = text;
  }

  // Legend, top right inside the frame.
  const int legend_width = std::max(140, text_size(best_text, 0.45).width + 20);
  const cv::Rect legend(plot.x + plot.width - legend_width - 10, plot.y + 10, legend_width,
                        best_text.empty() ? 52 : 72);
  cv::rectangle(img, legend, white, cv::FILLED);
  cv::rectangle(img, legend, grey, 1);
  const std::pair<const char*, cv::Scalar> entries[] = {{"train", train_colour}, {"validation", val_colour}};
  for (int k = 0; k < 2; ++k) {
    const int row = legend.y + 17 + 20 * k;
    cv::line(img, {legend.x + 10, row}, {legend.x + 40, row}, entries[k].second, 2, cv::LINE_AA);
    put_text(img, entries[k].first, {legend.x + 48, row + 5}, 0.5, black);
  }
  if (!best_text.empty()) put_text(img, best_text, {legend.x + 10, legend.y + 62}, 0.45, val_colour);

  const cv::Size t = text_size(title, 0.65);
  put_text(img, title, {(img.cols - t.width) / 2, 32}, 0.65, black);
  const cv::Size xl = text_size("epoch", 0.55);
  put_text(img, "epoch", {plot.x + (plot.width - xl.width) / 2, img.rows - 15}, 0.55, black);
  put_vertical_text(img, y.log ? "loss (log scale)" : "loss", {22, plot.y + plot.height / 2}, 0.55, black);
  return img;
}

}  // namespace

void write_training_plot(const fs::path& csv, const fs::path& png, const std::string& title) {
  const cv::Mat img = draw(read_log(csv), title);
  std::vector<unsigned char> bytes;
  if (!cv::imencode(".png", img, bytes)) throw Error(png.string() + ": cannot encode the plot");
  // Written beside and renamed: a viewer reloading the file never sees half of it.
  const fs::path part = png.string() + ".part";
  {
    std::ofstream out(part, std::ios::binary);
    if (!out ||
        !out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size())))
      throw Error(png.string() + ": cannot write");
  }
  std::error_code ec;
  fs::rename(part, png, ec);
  if (ec) {
    fs::remove(part, ec);
    throw Error(png.string() + ": cannot write");
  }
}

}  // namespace gopla::app
