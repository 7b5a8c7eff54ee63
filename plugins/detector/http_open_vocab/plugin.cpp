// Detector: an open-vocabulary detector server (a Grounding-DINO-style
// service) finds the objects of the scene's RGB image from a text prompt; the
// boxes become detections over the scene's points (docs/detector-protocol.md).
//
//   - id: detect
//     kind: detector
//     plugin: http_open_vocab
//     params:
//       url: http://127.0.0.1:8000/detect
//       categories: [mug, bowl, keyboard]  # always asked for; plus those the instruction names
//       from_instruction: true
//       box_threshold: 0.35                # boxes with a lower score are dropped
//       text_threshold: 0.25               # passed on; boxes with a lower text_score are dropped
//       timeout_s: 30
//       max_retries: 2
//       api_key_env: ""                    # NAME of a variable with a bearer token, if the server wants one
//
// Boxes become instances 2, 3, ... by decreasing score; their points are the
// scene points above the support plane inside the box at the box's object's
// depth (box_masks.hpp, docs/plugins/detectors.md).
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "box_masks.hpp"
#include "categories.hpp"
#include "gopla/detectors/detections_from_scene.hpp"
#include "gopla/detectors/height_band.hpp"
#include "gopla/geometry/scene_io.hpp"
#include "gopla/geometry/support.hpp"
#include "gopla/http/redact.hpp"
#include "gopla/http/retry.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/kernel/param_binding.hpp"
#include "gopla/kernel/plugin.hpp"
#include "gopla/stages/detector.hpp"
#include "protocol.hpp"

namespace gopla::plugins::http_open_vocab {

namespace {

double iou(const BoxDetection& a, const BoxDetection& b) {
  const double w = std::min(a.x1, b.x1) - std::max(a.x0, b.x0);
  const double h = std::min(a.y1, b.y1) - std::max(a.y0, b.y0);
  if (w <= 0 || h <= 0) return 0;
  return w * h / (a.area() + b.area() - w * h);
}

// Highest score first; a box overlapping a kept one of the same label by more than `limit` is a duplicate.
std::vector<BoxDetection> suppress_duplicates(std::vector<BoxDetection> boxes, double limit) {
  std::stable_sort(boxes.begin(), boxes.end(),
                   [](const auto& a, const auto& b) { return a.score > b.score; });
  std::vector<BoxDetection> kept;
  for (auto& b : boxes) {
    const bool duplicate = std::any_of(
        kept.begin(), kept.end(), [&](const auto& k) { return k.label == b.label && iou(k, b) > limit; });
    if (!duplicate) kept.push_back(std::move(b));
  }
  return kept;
}

// The detector's parameters, each declared once (gopla/kernel/param_binding.hpp).
struct HttpOpenVocabOptions {
  std::string url;
  std::vector<std::string> categories;
  bool from_instruction = false;
  double box_threshold = 0, text_threshold = 0, nms_iou = 0;
  std::string api_key_env;
  double timeout_s = 0;
  int max_retries = 0;
  double backoff_s = 0, max_retry_after_s = 0;
  detectors::HeightBand band;
  double depth_range = 0;
  std::int64_t min_points = 0;
  double below = 0;
};

// The default of `categories`: common tabletop objects.
ValueList common_categories() {
  ValueList common;
  for (const char* c : {"mug", "cup", "bowl", "plate", "bottle", "glass", "keyboard", "mouse", "laptop",
                        "monitor", "phone", "book", "pen", "box"})
    common.emplace_back(std::string(c));
  return common;
}

const ParamBindings<HttpOpenVocabOptions>& http_open_vocab_params() {
  using O = HttpOpenVocabOptions;
  static const auto bindings =
      ParamBindings<O>()
          .bind(&O::url, ParamSpec::string("url")
                             .def("http://127.0.0.1:8000/detect")
                             .describe("the detector server's endpoint (POST, JSON)"))
          .bind(&O::categories, ParamSpec::list("categories", ParamType::String)
                                    .def(common_categories())
                                    .describe("categories always asked for (the instruction's are added)"))
          .bind(&O::from_instruction,
                ParamSpec::boolean("from_instruction")
                    .def(true)
                    .describe(
                        "also ask for the categories the instruction names (the project's category table)"))
          .bind(&O::box_threshold, ParamSpec::real("box_threshold")
                                       .def(0.35)
                                       .range(0.0, 1.0)
                                       .describe("boxes scoring lower are dropped (sent to the server too)"))
          .bind(&O::text_threshold,
                ParamSpec::real("text_threshold")
                    .def(0.25)
                    .range(0.0, 1.0)
                    .describe("sent to the server; boxes whose text_score is lower are dropped"))
          .bind(&O::nms_iou,
                ParamSpec::real("nms_iou").def(0.8).range(0.0, 1.0).describe(
                    "a box overlapping a better one of the same label by more than this IoU is a duplicate"))
          .bind(&O::api_key_env,
                ParamSpec::string("api_key_env")
                    .def("")
                    .describe(
                        "NAME of an environment variable holding a bearer token for the server; empty: none"))
          .bind(&O::timeout_s, ParamSpec::real("timeout_s")
                                   .def(30.0)
                                   .range(0.05, 3600.0)
                                   .describe("s: limit of one HTTP exchange"))
          .bind(&O::max_retries, ParamSpec::integer("max_retries")
                                     .def(2)
                                     .range(0, 10)
                                     .describe("retries after 429, 5xx, a timeout or a refused connection"))
          .bind(&O::backoff_s,
                ParamSpec::real("backoff_s")
                    .def(0.5)
                    .range(0.0, 600.0)
                    .describe("s: first wait before a retry, doubled each time (Retry-After overrides it)"))
          .bind(&O::max_retry_after_s, ParamSpec::real("max_retry_after_s")
                                           .def(30.0)
                                           .range(0.0, 3600.0)
                                           .describe("s: a longer Retry-After is cut to this"))
          .include(&O::band, detectors::height_band_params())
          .bind(&O::depth_range,
                ParamSpec::real("depth_range")
                    .def(0.3)
                    .range(0.01, 10.0)
                    .describe(
                        "m: a box keeps its points within this of its object's depth (median depth of the "
                        "pixels only it claims): not the background"))
          .bind(&O::min_points, ParamSpec::integer("min_points")
                                    .def(30)
                                    .range(1, 1e7)
                                    .describe("boxes with fewer scene points are not detections"))
          .bind(&O::below, ParamSpec::real("below").def(0.02).range(0.0, 1.0).describe(
                               "m: points further under the plane are left out of the footprints"));
  return bindings;
}

class HttpOpenVocabDetector final : public Detector {
 public:
  explicit HttpOpenVocabDetector(const StageConfig& config)
      : HttpOpenVocabDetector(http_open_vocab_params().read(config.params)) {}

  static PluginDescriptor describe() {
    return http_open_vocab_params().declare(
        describe_kind("http_open_vocab", "1.0.0",
                      "objects of an RGB-D scene from an open-vocabulary detector server over HTTP "
                      "(docs/detector-protocol.md)"));
  }

  Detections detect(const DetectorInputs& in, RunContext& ctx) override {
    if (in.request.scene.empty() && !in.request.frame)
      throw InputError("http_open_vocab: the request names no scene");
    geometry::SceneReadOptions read;
    read.fit_support = false;
    Scene scene = geometry::read_request_scene(in.request, read);
    if (scene.frame.rgb.empty())
      throw InputError(scene.source +
                       ": the scene has no RGB image (http_open_vocab sends it to the detector)");
    scene.frame.instances = {};
    scene.frame.classes.clear();
    geometry::PlaneFitOptions plane;
    plane.distance_threshold = masks_.band.distance_threshold;
    try {
      scene.support = geometry::fit_support_plane(scene.cloud, plane);
    } catch (const InputError& e) {
      throw InputError(scene.source + ": " + e.what());
    }
    ctx.check();

    DetectRequest ask = ask_;
    ask.categories = from_instruction_
                         ? merge_categories(categories_in(in.request.instruction, table_), categories_)
                         : categories_;
    if (ask.categories.empty())
      throw InputError("http_open_vocab: nothing to look for (no categories, and none in the instruction)");
    const std::vector<BoxDetection> boxes =
        suppress_duplicates(call_server(scene.frame.rgb, ask, ctx), nms_iou_);
    ctx.check();

    label_boxes(scene, boxes, masks_);
    Detections detections = detectors::detections_from_scene(std::move(scene), options_);
    for (Detection& d : detections.items) {
      const auto k = static_cast<std::size_t>(d.id - 2);
      if (k < boxes.size()) d.score = boxes[k].score;
    }
    return detections;
  }

 private:
  explicit HttpOpenVocabDetector(HttpOpenVocabOptions o)
      : url_(std::move(o.url)),
        categories_(std::move(o.categories)),
        from_instruction_(o.from_instruction),
        api_key_env_(std::move(o.api_key_env)),
        timeout_s_(o.timeout_s),
        nms_iou_(o.nms_iou) {
    ask_.box_threshold = o.box_threshold;
    ask_.text_threshold = o.text_threshold;
    retry_.max_retries = o.max_retries;
    retry_.backoff_s = o.backoff_s;
    retry_.max_retry_after_s = o.max_retry_after_s;
    detectors::check_height_band(o.band, "http_open_vocab");
    masks_.band = o.band;
    masks_.depth_range = o.depth_range;
    options_.min_points = o.min_points;
    options_.below = o.below;
    if (const char* key = api_key_env_.empty() ? nullptr : std::getenv(api_key_env_.c_str())) api_key_ = key;
    if (url_.rfind("http://", 0) != 0 && url_.rfind("https://", 0) != 0)
      throw InputError("http_open_vocab: url must start with http:// or https:// (got '" +
                       http::redact(url_, api_key_) + "')");
    if (from_instruction_) table_ = geometry::CategoryTable::load(geometry::CategoryTable::default_file());
  }

  std::vector<BoxDetection> call_server(const RgbImage& rgb, const DetectRequest& ask,
                                        RunContext& ctx) const {
    http::Request request;
    request.url = url_;
    request.headers = {{"Content-Type", "application/json"}, {"Accept", "application/json"}};
    if (!api_key_.empty()) request.headers.emplace_back("Authorization", "Bearer " + api_key_);
    request.body = request_body(rgb, ask).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    request.timeout_s = timeout_s_;
    request.should_stop = [&ctx] { return ctx.should_stop(); };
    const http::Exchange exchange = http::send_with_retries(request, retry_);
    ctx.check();
    const std::string where = http::url_for_messages(url_);
    const std::string tries =
        std::to_string(exchange.attempts.size()) + (exchange.attempts.size() == 1 ? " attempt" : " attempts");
    if (!exchange.response) {
      const std::string why = exchange.error ? exchange.error->what() : where + ": no response";
      throw Error("http_open_vocab: " + http::redact(why, api_key_) + " (" + tries + ")");
    }
    const http::Response& response = *exchange.response;
    const std::string quote = http::excerpt(response.body, api_key_);
    if (response.status == 401 || response.status == 403) {
      throw InputError("http_open_vocab: HTTP " + std::to_string(response.status) + " from " + where +
                       ": the server refused the request" +
                       (api_key_env_.empty()
                            ? std::string(" (no token sent: set api_key_env)")
                            : " (token from the environment variable " + api_key_env_ + ")") +
                       ": " + quote);
    }
    if (response.status < 200 || response.status >= 300)
      throw Error("http_open_vocab: HTTP " + std::to_string(response.status) + " from " + where + " after " +
                  tries + ": " + quote);
    try {
      return read_reply(response.body, ask, rgb.width, rgb.height, quote);
    } catch (const Error& e) {
      throw Error("http_open_vocab: " + where + ": " + http::redact(e.what(), api_key_));
    }
  }

  std::string url_;
  std::vector<std::string> categories_;
  bool from_instruction_;
  std::string api_key_env_, api_key_;
  double timeout_s_;
  double nms_iou_;
  DetectRequest ask_;
  http::RetryPolicy retry_;
  MaskOptions masks_;
  detectors::DetectionOptions options_;
  geometry::CategoryTable table_;
};

}  // namespace

}  // namespace gopla::plugins::http_open_vocab

GOPLA_PLUGIN_LIBRARY(registrar) {
  registrar.add<gopla::plugins::http_open_vocab::HttpOpenVocabDetector>();
}
