#include "progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

#include <fmt/format.h>

namespace gopla::app {

namespace {

constexpr int kBarWidth = 30;
constexpr auto kLineEvery = std::chrono::seconds(10);

}  // namespace

Progress::Progress(bool enabled)
    : enabled_(enabled), tty_(isatty(STDERR_FILENO) != 0), start_(std::chrono::steady_clock::now()) {
  last_line_ = start_ - std::chrono::hours(1);
}

void Progress::restart() {
  start_ = std::chrono::steady_clock::now();
  last_line_ = start_ - std::chrono::hours(1);
  last_tenth_ = -1;
}

void Progress::show(double fraction, bool finished, const std::string& label, const std::string& counts,
                    const std::string& line_text) {
  if (!enabled_) return;
  fraction = std::clamp(fraction, 0.0, 1.0);
  if (tty_) {
    const int full = static_cast<int>(fraction * kBarWidth);
    draw(fmt::format("{} [{}{}] {}", label, std::string(static_cast<std::size_t>(full), '#'),
                     std::string(static_cast<std::size_t>(kBarWidth - full), '.'), counts));
    if (finished) {
      std::fprintf(stderr, "\n");
      shown_ = 0;
    }
    return;
  }
  const auto now = std::chrono::steady_clock::now();
  const int tenth = static_cast<int>(fraction * 10);
  if (!finished && tenth == last_tenth_ && now - last_line_ < kLineEvery) return;
  last_tenth_ = tenth;
  last_line_ = now;
  std::fprintf(stderr, "%s\n", line_text.c_str());
}

void Progress::line(const std::string& text) {
  if (!enabled_) return;
  clear();
  std::fprintf(stderr, "%s\n", text.c_str());
  std::fflush(stderr);
}

void Progress::clear() {
  if (!tty_ || shown_ == 0) return;
  std::fprintf(stderr, "\r%s\r", std::string(shown_, ' ').c_str());
  shown_ = 0;
}

double Progress::seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::draw(const std::string& text) {
  const std::size_t pad = shown_ > text.size() ? shown_ - text.size() : 0;
  std::fprintf(stderr, "\r%s%s", text.c_str(), std::string(pad, ' ').c_str());
  std::fflush(stderr);
  shown_ = text.size();
}

std::string duration_text(double seconds) {
  if (!(seconds >= 0) || seconds > 1e7) return "--";
  const auto s = static_cast<long>(seconds + 0.5);
  return s >= 3600 ? fmt::format("{}h{:02}m", s / 3600, s / 60 % 60)
                   : fmt::format("{}m{:02}s", s / 60, s % 60);
}

}  // namespace gopla::app
