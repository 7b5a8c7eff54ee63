// The detector protocol of docs/detector-protocol.md: the request's JSON and
// the reading of the server's reply.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gopla/types/image.hpp"

namespace gopla::plugins::http_open_vocab {

struct DetectRequest {
  std::vector<std::string> categories;  // what to look for
  double box_threshold = 0.35;
  double text_threshold = 0.25;
};

// One box of the reply, in pixels of the image sent: [x0, x1) x [y0, y1).
struct BoxDetection {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  std::string label;
  double score = 0;
  [[nodiscard]] double area() const { return (x1 - x0) * (y1 - y0); }
  [[nodiscard]] bool contains(double u, double v) const { return u >= x0 && u < x1 && v >= y0 && v < y1; }
};

// "mug . keyboard . red bottle ." (Grounding DINO's caption form).
[[nodiscard]] std::string caption(const std::vector<std::string>& categories);

// {"image": PNG data URL, "width", "height", "prompt", "categories", "box_threshold", "text_threshold"}.
[[nodiscard]] nlohmann::json request_body(const RgbImage& rgb, const DetectRequest& request);

// The reply's boxes, clipped to the image, with score >= box_threshold (and
// text_score >= text_threshold where given), labels mapped onto the asked
// categories where they name one. Throws gopla::Error naming the problem of a
// malformed reply (`quote` is how the reply may be shown: already redacted).
[[nodiscard]] std::vector<BoxDetection> read_reply(const std::string& body, const DetectRequest& request,
                                                   int width, int height, const std::string& quote);

// The asked category a server's label names: equal (case-insensitive), else the
// longest category contained in it ("a white coffee mug" -> "coffee mug"), else the label.
[[nodiscard]] std::string match_label(const std::string& label, const std::vector<std::string>& categories);

}  // namespace gopla::plugins::http_open_vocab
