#include "protocol.hpp"

#include <algorithm>
#include <cctype>

#include "gopla/http/encoding.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::plugins::http_open_vocab {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r\n.");
  if (a == std::string::npos) return {};
  const auto b = s.find_last_not_of(" \t\r\n.");
  return s.substr(a, b - a + 1);
}

}  // namespace

std::string caption(const std::vector<std::string>& categories) {
  std::string s;
  for (const auto& c : categories) s += (s.empty() ? "" : " ") + c + " .";
  return s;
}

nlohmann::json request_body(const RgbImage& rgb, const DetectRequest& request) {
  return {{"image", http::png_data_url(rgb)},
          {"width", rgb.width},
          {"height", rgb.height},
          {"prompt", caption(request.categories)},
          {"categories", request.categories},
          {"box_threshold", request.box_threshold},
          {"text_threshold", request.text_threshold}};
}

std::string match_label(const std::string& label, const std::vector<std::string>& categories) {
  const std::string l = lower(trim(label));
  std::string best;
  for (const auto& c : categories) {
    const std::string lc = lower(c);
    if (lc == l) return c;
    const auto at = l.find(lc);
    // Whole words only: "cup" is not in "cupboard".
    const bool word =
        at != std::string::npos && (at == 0 || !std::isalnum(static_cast<unsigned char>(l[at - 1]))) &&
        (at + lc.size() == l.size() || !std::isalnum(static_cast<unsigned char>(l[at + lc.size()])));
    if (word && lc.size() > best.size()) best = c;
  }
  return best.empty() ? trim(label) : best;
}

std::vector<BoxDetection> read_reply(const std::string& body, const DetectRequest& request, int width,
                                     int height, const std::string& quote) {
  const nlohmann::json reply = nlohmann::json::parse(body, nullptr, false);
  if (reply.is_discarded() || !reply.is_object())
    throw Error("the detector's reply is not a JSON object: " + quote);
  if (const auto e = reply.find("error"); e != reply.end() && !e->is_null())
    throw Error("the detector reports an error: " + quote);
  const auto list = reply.find("detections");
  if (list == reply.end() || !list->is_array())
    throw Error("the detector's reply has no \"detections\" array: " + quote);
  std::vector<BoxDetection> boxes;
  for (std::size_t k = 0; k < list->size(); ++k) {
    const nlohmann::json& d = (*list)[k];
    const std::string where = "detections[" + std::to_string(k) + "]";
    if (!d.is_object()) throw Error("the detector's reply: " + where + " is not an object");
    const auto box = d.find("box");
    if (box == d.end() || !box->is_array() || box->size() != 4 ||
        !std::all_of(box->begin(), box->end(), [](const nlohmann::json& v) { return v.is_number(); }))
      throw Error("the detector's reply: " + where + ".box must be [x0, y0, x1, y1] in pixels");
    const auto score = d.find("score");
    if (score == d.end() || !score->is_number())
      throw Error("the detector's reply: " + where + ".score must be a number");
    const auto label = d.find("label");
    if (label == d.end() || !label->is_string())
      throw Error("the detector's reply: " + where + ".label must be a string");
    BoxDetection b;
    b.x0 = std::clamp((*box)[0].get<double>(), 0.0, static_cast<double>(width));
    b.y0 = std::clamp((*box)[1].get<double>(), 0.0, static_cast<double>(height));
    b.x1 = std::clamp((*box)[2].get<double>(), 0.0, static_cast<double>(width));
    b.y1 = std::clamp((*box)[3].get<double>(), 0.0, static_cast<double>(height));
    b.score = score->get<double>();
    b.label = match_label(label->get<std::string>(), request.categories);
    if (b.x1 <= b.x0 || b.y1 <= b.y0 || b.label.empty()) continue;  // empty after clipping: outside the image
    if (b.score < request.box_threshold) continue;
    if (const auto t = d.find("text_score");
        t != d.end() && t->is_number() && t->get<double>() < request.text_threshold)
      continue;
    boxes.push_back(std::move(b));
  }
  return boxes;
}

}  // namespace gopla::plugins::http_open_vocab
