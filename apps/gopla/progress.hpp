// The progress of a long command on standard error, one printer for
// `gopla datagen`, `train` and `bench`: a bar redrawn in place on a terminal;
// elsewhere (a log, CI) a line at each tenth of the run and at most every
// 10 s, so that logs stay short.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace gopla::app {

class Progress {
 public:
  explicit Progress(bool enabled = true);

  // Starts a new run (an epoch): the tenths and the clock begin again.
  void restart();

  // `fraction` of the run done (`finished` at its end). On a terminal:
  // "<label> [#####.....] <counts>"; elsewhere `line`, when a tenth has
  // passed or 10 s since the last one.
  void show(double fraction, bool finished, const std::string& label, const std::string& counts,
            const std::string& line);

  // A whole line, after clearing the bar if one is drawn.
  void line(const std::string& text);

  // Ends a drawn bar (before an error message or a summary).
  void clear();

  // Seconds since the start (or the last restart).
  [[nodiscard]] double seconds() const;

 private:
  void draw(const std::string& text);

  bool enabled_, tty_;
  std::size_t shown_ = 0;  // characters of the bar drawn now
  int last_tenth_ = -1;
  std::chrono::steady_clock::time_point start_, last_line_;
};

// "1m02s", "2h05m"; "--" when unknown.
[[nodiscard]] std::string duration_text(double seconds);

}  // namespace gopla::app
