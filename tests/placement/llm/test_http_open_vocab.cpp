// The http_open_vocab detector against a loopback detector server
// (docs/detector-protocol.md) on a rendered tabletop: boxes become detections
// whose footprints match the ground truth; thresholds, duplicates, malformed
// replies, 401, 500 then success, refused connections, and the planted key.
#include <unistd.h>

#include <filesystem>
#include <optional>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "../detector/synthetic_scene.hpp"
#include "gopla/http/encoding.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/kernel/stage_runner.hpp"
#include "gopla/types/detections.hpp"
#include "gopla/types/request.hpp"
#include "gopla/types/scene.hpp"
#include "llm_fixture.hpp"
#include "loopback_server.hpp"

namespace gopla::test {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

struct Outcome {
  std::optional<Detections> detections;
  std::string result_json;
  std::string error;
  bool input_error = false;
};

class OpenVocab : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    (void)llm_registry();
    dir_ = new fs::path(fs::temp_directory_path() / ("gopla-llm-open-vocab-" + std::to_string(::getpid())));
    write_synthetic_scene(*dir_, known_objects());
    Request request;
    request.scene = *dir_;
    truth_ = new Detections(run("gt_instances", "{}", request).detections.value());
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete truth_;
  }

  static Outcome run(const std::string& plugin, const std::string& params, const Request& request) {
    Outcome out;
    try {
      const RunResult result =
          run_single_stage(llm_registry(), "kind: detector\nplugin: " + plugin + "\nparams: " + params,
                           {{"request", Payload::make(request)}});
      out.detections = result.find("stage.detections")->get<Detections>();
      json j;
      gopla_payload_to_json(*out.detections, j);
      out.result_json = j.dump();
    } catch (const InputError& e) {
      out.error = e.what();
      out.input_error = true;
    } catch (const std::exception& e) {
      out.error = e.what();
    }
    EXPECT_NO_KEY(out.result_json);
    EXPECT_NO_KEY(out.error);
    return out;
  }

  Outcome detect(const Extra& extra = {}, const std::string& instruction = "put the pen next to the mug") {
    Request request;
    request.scene = *dir_;
    request.instruction = instruction;
    return run("http_open_vocab", params(extra), request);
  }
  // Params for the server with fast retries; `extra` overrides or adds entries.
  std::string params(const Extra& extra) const {
    Extra p{{"url", "'" + server_.url("/detect") + "'"},
            {"categories", "[box, can, book, milk carton, mug]"},
            {"api_key_env", kKeyVariable},
            {"timeout_s", "2"},
            {"max_retries", "2"},
            {"backoff_s", "0.02"},
            {"min_height", "0.002"}};  // the rendered table is exact: nearly every object point counts
    for (const auto& [k, v] : extra) p[k] = v;
    return flow_map(p);
  }

  // The ground truth's boxes, a few pixels larger, labelled as a detector would ("a red box").
  static json truth_boxes() {
    json list = json::array();
    double score = 0.95;
    for (const Detection& d : truth_->items) {
      list.push_back(
          {{"box", {d.box.x - 3, d.box.y - 3, d.box.x + d.box.width + 3, d.box.y + d.box.height + 3}},
           {"label", "a " + d.colour + " " + d.class_name},
           {"score", score}});
      score -= 0.05;
    }
    return list;
  }

  static const Detection* by_class(const Detections& d, const std::string& cls) {
    for (const auto& x : d.items) {
      if (x.class_name == cls) return &x;
    }
    return nullptr;
  }

  static fs::path* dir_;
  static Detections* truth_;
  LoopbackServer server_;
};

fs::path* OpenVocab::dir_ = nullptr;
Detections* OpenVocab::truth_ = nullptr;

TEST_F(OpenVocab, BoxesBecomeDetectionsWithTheTruesFootprints) {
  ASSERT_EQ(truth_->items.size(), known_objects().size());
  server_.script("/detect", {ScriptedReply{200, json{{"detections", truth_boxes()}}.dump()}});
  const Outcome out = detect();
  ASSERT_TRUE(out.detections) << out.error;
  ASSERT_EQ(out.detections->items.size(), truth_->items.size());
  for (const Detection& t : truth_->items) {
    const Detection* d = by_class(*out.detections, t.class_name);
    ASSERT_NE(d, nullptr) << t.class_name;
    EXPECT_LT((d->center.head<2>() - t.center.head<2>()).norm(), 0.01) << t.class_name;
    EXPECT_NEAR(d->size.x(), t.size.x(), 0.01) << t.class_name;
    EXPECT_NEAR(d->size.y(), t.size.y(), 0.01) << t.class_name;
    // Fewer: the bottom distance_threshold (1 cm) of every object is the support's band.
    EXPECT_LE(d->points, t.points) << t.class_name;
    EXPECT_GE(static_cast<double>(d->points), 0.85 * static_cast<double>(t.points)) << t.class_name;
    EXPECT_LT(d->score, 1.0);
  }
  // Ids by decreasing score, from 2; the masks carry them.
  EXPECT_EQ(out.detections->items.front().id, 2);
  EXPECT_DOUBLE_EQ(out.detections->items.front().score, 0.95);
  ASSERT_TRUE(out.detections->scene);
  EXPECT_EQ(out.detections->scene->support_instance, 1);

  // The request: the image as a PNG data URL, the categories and thresholds, the token.
  const auto requests = server_.requests();
  ASSERT_EQ(requests.size(), 1U);
  EXPECT_EQ(requests[0].authorization, std::string("Bearer ") + kPlantedKey);
  const json body = json::parse(requests[0].body);
  EXPECT_EQ(body["width"], 640);
  EXPECT_EQ(body["height"], 480);
  EXPECT_DOUBLE_EQ(body["box_threshold"].get<double>(), 0.35);
  EXPECT_DOUBLE_EQ(body["text_threshold"].get<double>(), 0.25);
  // The instruction's categories first, in its order, then the configured ones.
  EXPECT_EQ(body["categories"], json({"pen", "mug", "box", "can", "book", "milk carton"}));
  EXPECT_EQ(body["prompt"], "pen . mug . box . can . book . milk carton .");
  const std::string url = body["image"];
  const std::string prefix = "data:image/png;base64,";
  ASSERT_EQ(url.rfind(prefix, 0), 0U);
  const cv::Mat image = cv::imdecode(http::base64_decode(url.substr(prefix.size())), cv::IMREAD_COLOR);
  EXPECT_EQ(image.cols, 640);
  EXPECT_EQ(image.rows, 480);
}

TEST_F(OpenVocab, InstructionCategoriesAreAsked) {
  server_.script("/detect", {ScriptedReply{200, R"({"detections": []})"}});
  const Outcome out = detect({{"categories", "[bowl]"}},
                             "Can you put the fork left of the laptop and the plates? I'm left-handed");
  ASSERT_TRUE(out.detections) << out.error;
  EXPECT_TRUE(out.detections->items.empty());  // nothing found is not an error
  const json body = json::parse(server_.requests().at(0).body);
  const auto categories = body["categories"].get<std::vector<std::string>>();
  EXPECT_NE(std::find(categories.begin(), categories.end(), "laptop"), categories.end()) << body["prompt"];
  EXPECT_NE(std::find(categories.begin(), categories.end(), "plate"), categories.end()) << body["prompt"];
  EXPECT_EQ(std::find(categories.begin(), categories.end(), "can"), categories.end())
      << body["prompt"];  // "Can you"
  EXPECT_EQ(categories.back(), "bowl");
}

TEST_F(OpenVocab, ThresholdsAndDuplicatesDropBoxes) {
  json boxes = truth_boxes();
  json weak = boxes[0];
  weak["score"] = 0.2;  // under box_threshold
  json vague = boxes[1];
  vague["text_score"] = 0.1;  // under text_threshold
  json twin = boxes[2];
  twin["score"] = 0.5;  // the same box again, lower: a duplicate
  twin["box"][0] = twin["box"][0].get<double>() + 1;
  json outside = {{"box", {700, 500, 800, 600}}, {"label", "mug"}, {"score", 0.9}};  // off the image
  json reply = {{"detections", {boxes[2], weak, vague, twin, outside}}};
  server_.script("/detect", {ScriptedReply{200, reply.dump()}});
  const Outcome out = detect();
  ASSERT_TRUE(out.detections) << out.error;
  ASSERT_EQ(out.detections->items.size(), 1U);
  EXPECT_EQ(out.detections->items[0].class_name, truth_->items[2].class_name);
}

TEST_F(OpenVocab, MalformedReplyIsAnError) {
  server_.script("/detect",
                 {ScriptedReply{200, R"({"detections": [{"box": [1, 2, 3], "label": "mug", "score": 1}]})"}});
  const Outcome out = detect();
  ASSERT_FALSE(out.detections);
  EXPECT_FALSE(out.input_error);
  EXPECT_NE(out.error.find("detections[0].box must be [x0, y0, x1, y1]"), std::string::npos) << out.error;
}

TEST_F(OpenVocab, ServerErrorThenSuccess) {
  server_.script("/detect", {ScriptedReply{500, "busy"},
                             ScriptedReply{200, json{{"detections", truth_boxes()}}.dump()}});
  const Outcome out = detect();
  ASSERT_TRUE(out.detections) << out.error;
  EXPECT_EQ(out.detections->items.size(), truth_->items.size());
  EXPECT_EQ(server_.requests().size(), 2U);
}

TEST_F(OpenVocab, UnauthorizedIsAnInputErrorWithoutTheKey) {
  ScriptedReply refused{401};
  refused.echo_authorization = true;
  server_.script("/detect", {refused});
  const Outcome out = detect();
  ASSERT_FALSE(out.detections);
  EXPECT_TRUE(out.input_error);
  EXPECT_NE(out.error.find("HTTP 401"), std::string::npos) << out.error;
  EXPECT_EQ(server_.requests().size(), 1U);
}

TEST_F(OpenVocab, ConnectionRefusedAndTimeout) {
  Request request;
  request.scene = *dir_;
  const std::string refused = "{url: 'http://127.0.0.1:" + std::to_string(closed_port()) +
                              "/detect', max_retries: 1, backoff_s: 0.01}";
  const Outcome down = run("http_open_vocab", refused, request);
  ASSERT_FALSE(down.detections);
  EXPECT_NE(down.error.find("cannot connect"), std::string::npos) << down.error;
  EXPECT_NE(down.error.find("2 attempts"), std::string::npos) << down.error;

  server_.script("/detect", {ScriptedReply{200, R"({"detections": []})", {}, 1.0}});
  const Outcome slow = detect({{"timeout_s", "0.2"}, {"max_retries", "0"}});
  ASSERT_FALSE(slow.detections);
  EXPECT_NE(slow.error.find("timeout"), std::string::npos) << slow.error;
}

}  // namespace
}  // namespace gopla::test
