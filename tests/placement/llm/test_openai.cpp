// The openai translator against a loopback Chat Completions server: a valid
// answer, replies that break the schema (and their repair), timeouts, refused
// connections, 401, 429 with Retry-After, 500 then success; the plans, the
// retries, the fallback, the notes, and the planted key nowhere but the header.
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "gopla/http/encoding.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/kernel/stage_runner.hpp"
#include "gopla/types/detections.hpp"
#include "gopla/types/plans.hpp"
#include "gopla/types/request.hpp"
#include "gopla/types/scene.hpp"
#include "llm_fixture.hpp"
#include "loopback_server.hpp"

namespace gopla::test {
namespace {

using nlohmann::json;

// A desk: mug 2 (left), keyboard 3 (middle), bowl 4 (right), with a 160 x 120 grey image.
Detections desk() {
  Detections d;
  d.support_min = {-0.6, -0.4};
  d.support_max = {0.6, 0.4};
  auto add = [&](int id, const std::string& cls, double x, double y, Eigen::Vector3d size, Box2D box) {
    Detection det;
    det.id = id;
    det.class_name = cls;
    det.colour = "white";
    det.center = {x, y, size.z() / 2};
    det.size = size;
    det.box = box;
    det.points = 500;
    d.items.push_back(det);
  };
  add(2, "mug", -0.3, 0.1, {0.1, 0.1, 0.1}, {20, 40, 20, 25});
  add(3, "keyboard", 0.0, 0.0, {0.4, 0.15, 0.03}, {50, 60, 60, 20});
  add(4, "bowl", 0.35, 0.1, {0.15, 0.15, 0.08}, {125, 45, 25, 20});
  auto scene = std::make_shared<Scene>();
  scene->frame.rgb = RgbImage(160, 120, 3, 128);
  d.scene = scene;
  return d;
}

std::string completion(const std::string& content) {
  return json{{"id", "chatcmpl-test"},
              {"object", "chat.completion"},
              {"choices",
               {{{"index", 0},
                 {"message", {{"role", "assistant"}, {"content", content}}},
                 {"finish_reason", "stop"}}}}}
      .dump();
}

ScriptedReply ok(const std::string& content) {
  return {200, completion(content)};
}

const std::string kLeftOfMug =
    R"({"plans": [{"anchor": 2, "relation": "left"}], "rationale": "left of the mug"})";

struct Outcome {
  std::optional<Plans> plans;
  std::string result_json;  // the plans as the result file renders them
  std::string error;        // what the stage threw, if it did
  bool input_error = false;
  bool cancelled = false;
  std::string logs;  // stderr and stdout during the run
  double seconds = 0;
};

class OpenAi : public ::testing::Test {
 protected:
  void SetUp() override { (void)llm_registry(); }

  // Params for the server with fast retries; `extra` overrides or adds entries.
  std::string params(const Extra& extra = {}) const { return params_for(server_.url("/v1"), extra); }
  static std::string params_for(const std::string& base_url, const Extra& extra) {
    Extra p{{"base_url", "'" + base_url + "'"},
            {"model", "test-model"},
            {"api_key_env", kKeyVariable},
            {"timeout_s", "2"},
            {"max_retries", "2"},
            {"backoff_s", "0.02"}};
    for (const auto& [k, v] : extra) p[k] = v;
    return flow_map(p);
  }

  // The stage's params with its nested fallback emptied: the model's failure is the stage's.
  static std::string without_fallback(const std::string& params) { return params + "\nfallback: none"; }

  // Runs the stage `plugin: openai`, `params: PARAMS` (and any stage lines after them).
  static Outcome translate(const std::string& params,
                           const std::string& instruction = "put the pen to the left of the mug",
                           const RunOptions& options = {}, const std::filesystem::path& reference = {}) {
    Request request;
    request.instruction = instruction;
    request.object = "pen";
    request.reference = reference;
    const RunInputs inputs{{"request", Payload::make(request)}, {"detections", Payload::make(desk())}};
    Outcome out;
    ::testing::internal::CaptureStderr();
    ::testing::internal::CaptureStdout();
    const auto start = std::chrono::steady_clock::now();
    try {
      const RunResult result = run_single_stage(
          llm_registry(), "kind: translator\nplugin: openai\nparams: " + params, inputs, options);
      out.plans = result.find("stage.plans")->get<Plans>();
      json j;
      gopla_payload_to_json(*out.plans, j);
      out.result_json = j.dump();
    } catch (const InputError& e) {
      out.error = e.what();
      out.input_error = true;
    } catch (const CancelledError& e) {
      out.error = e.what();
      out.cancelled = true;
    } catch (const std::exception& e) {
      out.error = e.what();
    }
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.logs = ::testing::internal::GetCapturedStderr() + ::testing::internal::GetCapturedStdout();
    EXPECT_NO_KEY(out.result_json);
    EXPECT_NO_KEY(out.error);
    EXPECT_NO_KEY(out.logs);
    return out;
  }

  static std::string notes(const Plans& plans) {
    std::string s;
    for (const auto& n : plans.notes) s += n + "\n";
    return s;
  }

  std::vector<RecordedRequest> chat_requests() const { return server_.requests(); }

  LoopbackServer server_;
};

TEST_F(OpenAi, ValidAnswerGivesTheModelsPlans) {
  server_.script(
      "/v1/chat/completions",
      {ok(R"({"plans": [{"anchor": 3, "relation": "right-front"}, {"anchor": 4, "relation": "left"}],
                        "rationale": "between keyboard and bowl"})")});
  const Outcome out = translate(params());
  ASSERT_TRUE(out.plans) << out.error;
  ASSERT_EQ(out.plans->items.size(), 2U);
  EXPECT_EQ(out.plans->items[0].anchor_id, 3);
  EXPECT_EQ(out.plans->items[0].anchor_class, "keyboard");
  EXPECT_EQ(out.plans->items[0].relation, Relation::RightFront);
  EXPECT_EQ(out.plans->items[1].anchor_id, 4);
  EXPECT_EQ(out.plans->items[1].relation, Relation::Left);
  EXPECT_EQ(out.plans->translator, "openai");
  EXPECT_EQ(out.plans->rationale, "between keyboard and bowl");
  EXPECT_TRUE(out.plans->notes.empty()) << notes(*out.plans);

  // What the server saw: one request, the key as a bearer token, the model, the
  // schema, the nine relations, the instruction and a set-of-mark PNG.
  const auto requests = chat_requests();
  ASSERT_EQ(requests.size(), 1U);
  EXPECT_EQ(requests[0].authorization, std::string("Bearer ") + kPlantedKey);
  const json body = json::parse(requests[0].body);
  EXPECT_EQ(body["model"], "test-model");
  EXPECT_EQ(body["response_format"]["type"], "json_schema");
  EXPECT_EQ(body["response_format"]["json_schema"]["schema"]["properties"]["plans"]["items"]["properties"]
                ["anchor"]["enum"],
            json({2, 3, 4}));
  const std::string system = body["messages"][0]["content"];
  for (const char* r : {"- left:", "- right:", "- front:", "- behind:", "- on:",
                        "- left-front, left-behind, right-front, right-behind:"})
    EXPECT_NE(system.find(r), std::string::npos) << r;
  EXPECT_EQ(body["messages"][0]["role"], "system");
  const json& user = body["messages"][1]["content"];
  ASSERT_TRUE(user.is_array());
  EXPECT_NE(user[0]["text"].get<std::string>().find("put the pen to the left of the mug"), std::string::npos);
  EXPECT_NE(user[0]["text"].get<std::string>().find("id 3: keyboard"), std::string::npos);
  const std::string url = user[1]["image_url"]["url"];
  const std::string prefix = "data:image/png;base64,";
  ASSERT_EQ(url.rfind(prefix, 0), 0U);
  const std::vector<std::uint8_t> png = http::base64_decode(url.substr(prefix.size()));
  const cv::Mat image = cv::imdecode(png, cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 160);
  EXPECT_EQ(image.rows, 120);
  // The keyboard's box is drawn: its left edge is no longer the grey background.
  const cv::Vec3b edge = image.at<cv::Vec3b>(70, 50);
  EXPECT_NE(edge, cv::Vec3b(128, 128, 128));
  EXPECT_EQ(image.at<cv::Vec3b>(110, 5), cv::Vec3b(128, 128, 128));  // far from every box
}

// The paper's multi-modal goal: a reference arrangement goes to the model as a
// second picture after the scene's, and the instruction may be empty.
TEST_F(OpenAi, ReferencePictureIsSentAfterTheScene) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("gopla-openai-reference-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  cv::imwrite((dir / "rgb.png").string(), cv::Mat(480, 640, CV_8UC3, cv::Scalar(10, 200, 30)));
  server_.script("/v1/chat/completions", {ok(kLeftOfMug)});
  const Outcome out =
      translate(params({{"reference", "'" + dir.string() + "'"}, {"image_max_side", "320"}}), "");
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(out.plans) << out.error;
  const json body = json::parse(chat_requests().at(0).body);
  const json& user = body["messages"][1]["content"];
  ASSERT_EQ(user.size(), 4U) << user.dump().substr(0, 400);
  EXPECT_NE(user[0]["text"].get<std::string>().find("copy the reference arrangement"), std::string::npos);
  EXPECT_NE(user[2]["text"].get<std::string>().find("Reference arrangement"), std::string::npos);
  const std::string url = user[3]["image_url"]["url"];
  const std::string prefix = "data:image/png;base64,";
  ASSERT_EQ(url.rfind(prefix, 0), 0U);
  const cv::Mat image = cv::imdecode(http::base64_decode(url.substr(prefix.size())), cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 320);
  EXPECT_EQ(image.at<cv::Vec3b>(100, 100), cv::Vec3b(10, 200, 30));
}

TEST_F(OpenAi, AnUnreadableReferenceIsAnInputError) {
  const Outcome out = translate(params({{"reference", "/nonexistent/reference.png"}}));
  EXPECT_TRUE(out.input_error) << out.error;
  EXPECT_NE(out.error.find("/nonexistent/reference.png"), std::string::npos) << out.error;
}

// The request's reference (gopla place --reference) wins over the `reference` parameter.
TEST_F(OpenAi, TheRequestsReferenceWinsOverTheParameter) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("gopla-openai-request-reference-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  cv::imwrite((dir / "rgb.png").string(), cv::Mat(480, 640, CV_8UC3, cv::Scalar(10, 200, 30)));
  cv::imwrite((dir / "asked.png").string(), cv::Mat(100, 200, CV_8UC3, cv::Scalar(200, 20, 40)));
  server_.script("/v1/chat/completions", {ok(kLeftOfMug)});
  const Outcome out = translate(params({{"reference", "'" + dir.string() + "'"}}), "", {}, dir / "asked.png");
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(out.plans) << out.error;
  const json body = json::parse(chat_requests().at(0).body);
  const json& user = body["messages"][1]["content"];
  ASSERT_EQ(user.size(), 4U) << user.dump().substr(0, 400);
  const std::string url = user[3]["image_url"]["url"];
  const std::string prefix = "data:image/png;base64,";
  ASSERT_EQ(url.rfind(prefix, 0), 0U);
  const cv::Mat image = cv::imdecode(http::base64_decode(url.substr(prefix.size())), cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 200);
  EXPECT_EQ(image.at<cv::Vec3b>(50, 50), cv::Vec3b(200, 20, 40));
}

// The fallback is a nested stage the kernel builds from the registry: its
// params are those written under `fallback:`.
TEST_F(OpenAi, TheFallbackTakesItsParamsFromTheYaml) {
  const std::string failing =
      params_for("http://127.0.0.1:" + std::to_string(closed_port()) + "/v1", {{"max_retries", "0"}});
  // The default rule_based takes the cup for the mug.
  const Outcome cup = translate(failing, "put the pen to the left of the cup");
  ASSERT_TRUE(cup.plans) << cup.error;
  EXPECT_EQ(cup.plans->translator, "rule_based");
  ASSERT_FALSE(cup.plans->items.empty());
  EXPECT_EQ(cup.plans->items[0].anchor_id, 2);
  // Told to take no other category for the one named, it finds no anchor.
  const Outcome strict =
      translate(failing + "\nfallback: { plugin: rule_based, params: { synonym_threshold: 1.0 } }",
                "put the pen to the left of the cup");
  EXPECT_FALSE(strict.plans);
  EXPECT_NE(strict.error.find("; the fallback rule_based: "), std::string::npos) << strict.error;
}

TEST_F(OpenAi, TheFallbackIsListedAndValidated) {
  LoadOptions load;
  load.sources = {{"request", "gopla.Request", true, "the request"},
                  {"detections", "gopla.Detections", true, "the detections"}};
  auto pipeline = [](const std::string& lines) {
    return "gopla: 1\nstages:\n  - id: translate\n    kind: translator\n    plugin: openai\n" + lines;
  };
  auto validate = [&](const std::string& lines) {
    return Pipeline::validate_string(llm_registry(), pipeline(lines), "p.yaml", load).str();
  };
  const std::vector<StageSummary> stages =
      Pipeline::load_string(llm_registry(), pipeline(""), "p.yaml", load).stages();
  std::vector<std::string> nested;
  for (const NestedSummary& n : stages.at(0).nested)
    nested.push_back(n.slot + ": " + (n.plugin.empty() ? "none" : n.plugin));
  EXPECT_EQ(nested, (std::vector<std::string>{"fallback: rule_based", "fallback.reference: reference"}));
  EXPECT_EQ(validate("    fallback: none\n"), "");
  EXPECT_NE(validate("    fallback: rule_basd\n")
                .find("p.yaml:6:15: error: stage 'translate' nested stage 'fallback': unknown translator "
                      "plugin 'rule_basd'; did you mean 'rule_based'?"),
            std::string::npos)
      << validate("    fallback: rule_basd\n");
  // Where the fallback once was, a parameter: the message says where it went.
  EXPECT_NE(
      validate("    params: { fallback: none }\n")
          .find("p.yaml:6:15: error: stage 'translate': 'fallback' of plugin 'openai' is a nested stage, "
                "not a parameter"),
      std::string::npos)
      << validate("    params: { fallback: none }\n");
}

TEST_F(OpenAi, SchemaInThePromptWhenJsonSchemaIsOff) {
  server_.script("/v1/chat/completions", {ok(kLeftOfMug)});
  const Outcome out = translate(params({{"json_schema", "false"}, {"send_image", "false"}}));
  ASSERT_TRUE(out.plans) << out.error;
  const json body = json::parse(chat_requests().at(0).body);
  EXPECT_FALSE(body.contains("response_format"));
  EXPECT_NE(body["messages"][0]["content"].get<std::string>().find("JSON Schema"), std::string::npos);
  EXPECT_TRUE(body["messages"][1]["content"].is_string());  // text only
}

TEST_F(OpenAi, ProseAroundTheJsonIsTolerated) {
  server_.script("/v1/chat/completions", {ok("Sure! Here are the plans:\n```json\n" + kLeftOfMug +
                                             "\n```\nLet me know {if} you need more.")});
  const Outcome out = translate(params());
  ASSERT_TRUE(out.plans) << out.error;
  ASSERT_EQ(out.plans->items.size(), 1U);
  EXPECT_EQ(out.plans->items[0].anchor_id, 2);
  EXPECT_EQ(out.plans->items[0].relation, Relation::Left);
  EXPECT_EQ(chat_requests().size(), 1U);  // no repair needed
}

TEST_F(OpenAi, UnknownAnchorGetsOneRepairRequest) {
  server_.script(
      "/v1/chat/completions",
      {ok(R"({"plans": [{"anchor": 99, "relation": "left"}], "rationale": "x"})"), ok(kLeftOfMug)});
  const Outcome out = translate(params());
  ASSERT_TRUE(out.plans) << out.error;
  EXPECT_EQ(out.plans->translator, "openai");
  ASSERT_EQ(out.plans->items.size(), 1U);
  EXPECT_EQ(out.plans->items[0].anchor_id, 2);
  const auto requests = chat_requests();
  ASSERT_EQ(requests.size(), 2U);
  // The repair quotes the error after the model's own reply.
  const json messages = json::parse(requests[1].body)["messages"];
  ASSERT_EQ(messages.size(), 4U);
  EXPECT_EQ(messages[2]["role"], "assistant");
  EXPECT_NE(messages[3]["content"].get<std::string>().find("anchor 99 is not a marked object (ids: 2, 3, 4)"),
            std::string::npos)
      << messages[3]["content"];
  EXPECT_NE(notes(*out.plans).find("the repair request fixed it"), std::string::npos) << notes(*out.plans);
}

// An anchor no int holds was cast regardless (undefined; found by fuzz_llm_reply).
TEST_F(OpenAi, AnAnchorBeyondIntIsNotAnId) {
  server_.script(
      "/v1/chat/completions",
      {ok(R"({"plans": [{"anchor": 9.1e128, "relation": "left"}], "rationale": "x"})"), ok(kLeftOfMug)});
  const Outcome out = translate(params());
  ASSERT_TRUE(out.plans) << out.error;
  const auto requests = chat_requests();
  ASSERT_EQ(requests.size(), 2U);
  const json messages = json::parse(requests[1].body)["messages"];
  EXPECT_NE(messages[3]["content"].get<std::string>().find("\"anchor\" must be an object id (an integer)"),
            std::string::npos)
      << messages[3]["content"];
}

TEST_F(OpenAi, UnknownRelationTwiceFallsBackToRuleBased) {
  server_.script("/v1/chat/completions", {ok(R"({"plans": [{"anchor": 2, "relation": "under"}]})")});
  const Outcome out = translate(params());
  ASSERT_TRUE(out.plans) << out.error;
  EXPECT_EQ(chat_requests().size(), 2U);  // the reply and one repair, no more
  // The rule-based translator's answer to the same instruction.
  EXPECT_EQ(out.plans->translator, "rule_based");
  ASSERT_EQ(out.plans->items.size(), 1U);
  EXPECT_EQ(out.plans->items[0].anchor_id, 2);
  EXPECT_EQ(out.plans->items[0].relation, Relation::Left);
  ASSERT_FALSE(out.plans->notes.empty());
  const std::string why = out.plans->notes[0];
  EXPECT_NE(why.find("relation 'under' is not one of left, right"), std::string::npos) << why;
  EXPECT_NE(why.find("fallback translator rule_based"), std::string::npos) << why;
  EXPECT_NE(out.result_json.find("\"notes\""), std::string::npos);  // recorded in the result
}

TEST_F(OpenAi, TooManyPlansOrNoneAreInvalid) {
  server_.script("/v1/chat/completions",
                 {ok(R"({"plans": [{"anchor": 2, "relation": "left"}, {"anchor": 3, "relation": "on"}]})"),
                  ok(R"({"plans": []})")});
  const Outcome out = translate(without_fallback(params({{"max_plans", "1"}})));
  ASSERT_FALSE(out.plans);
  EXPECT_NE(out.error.find("2 plans given, at most 1 allowed"), std::string::npos) << out.error;
  EXPECT_NE(out.error.find("\"plans\" is empty"), std::string::npos) << out.error;
}

TEST_F(OpenAi, TimeoutIsRetriedThenFallsBack) {
  server_.script("/v1/chat/completions", {ScriptedReply{200, completion(kLeftOfMug), {}, 1.5}});
  const Outcome out = translate(params({{"timeout_s", "0.25"}, {"max_retries", "1"}}));
  ASSERT_TRUE(out.plans) << out.error;
  EXPECT_EQ(out.plans->translator, "rule_based");
  EXPECT_EQ(chat_requests().size(), 2U);
  const std::string n = notes(*out.plans);
  EXPECT_NE(n.find("timeout"), std::string::npos) << n;
  EXPECT_NE(n.find("2 attempts"), std::string::npos) << n;
  EXPECT_LT(out.seconds, 1.4);  // two 0.25 s timeouts and a short backoff, not the server's 1.5 s
}

TEST_F(OpenAi, ConnectionRefusedFallsBackOrFails) {
  const std::string base = "http://127.0.0.1:" + std::to_string(closed_port()) + "/v1";
  const Outcome out = translate(params_for(base, {{"max_retries", "1"}}));
  ASSERT_TRUE(out.plans) << out.error;
  EXPECT_EQ(out.plans->translator, "rule_based");
  EXPECT_NE(notes(*out.plans).find("cannot connect"), std::string::npos) << notes(*out.plans);

  const Outcome fails = translate(without_fallback(params_for(base, {{"max_retries", "0"}})));
  ASSERT_FALSE(fails.plans);
  EXPECT_FALSE(fails.input_error);
  EXPECT_NE(fails.error.find("cannot connect"), std::string::npos) << fails.error;
  EXPECT_NE(fails.error.find("/v1/chat/completions"), std::string::npos) << fails.error;
}

TEST_F(OpenAi, UnauthorizedIsNotRetriedAndNeverQuotesTheKey) {
  // The server echoes the Authorization header in its error message, as some do.
  ScriptedReply refused{401};
  refused.echo_authorization = true;
  server_.script("/v1/chat/completions", {refused});
  const Outcome out = translate(params({{"max_retries", "3"}}));
  ASSERT_TRUE(out.plans) << out.error;
  EXPECT_EQ(chat_requests().size(), 1U);
  EXPECT_EQ(out.plans->translator, "rule_based");
  const std::string n = notes(*out.plans);
  EXPECT_NE(n.find("HTTP 401"), std::string::npos) << n;
  EXPECT_NE(n.find(std::string("environment variable ") + kKeyVariable), std::string::npos) << n;
  EXPECT_NE(n.find("Incorrect API key provided"), std::string::npos) << n;  // the server's words, redacted
  EXPECT_NO_KEY(n);

  ScriptedReply forbidden{403};
  forbidden.echo_authorization = true;
  server_.script("/v1/chat/completions", {forbidden});
  const Outcome fails = translate(without_fallback(params()));
  ASSERT_FALSE(fails.plans);
  EXPECT_TRUE(fails.input_error);  // a configuration problem: exit status 2
  EXPECT_NE(fails.error.find("HTTP 403"), std::string::npos) << fails.error;
  EXPECT_EQ(chat_requests().size(), 2U);
}

TEST_F(OpenAi, MissingKeyVariableSendsNoAuthorization) {
  server_.script("/v1/chat/completions", {ScriptedReply{401, R"({"error": {"message": "key required"}})"}});
  const Outcome out = translate(without_fallback(params({{"api_key_env", "GOPLA_TEST_NO_SUCH_VARIABLE"}})));
  ASSERT_FALSE(out.plans);
  EXPECT_EQ(chat_requests().at(0).authorization, "");
  EXPECT_NE(out.error.find("GOPLA_TEST_NO_SUCH_VARIABLE is not set"), std::string::npos) << out.error;
}

TEST_F(OpenAi, RateLimitHonoursRetryAfter) {
  server_.script(
      "/v1/chat/completions",
      {ScriptedReply{429, R"({"error": {"message": "slow down"}})", {{"Retry-After", "1"}}}, ok(kLeftOfMug)});
  const Outcome out = translate(params({{"backoff_s", "0.01"}}));
  ASSERT_TRUE(out.plans) << out.error;
  EXPECT_EQ(out.plans->translator, "openai");
  const auto requests = chat_requests();
  ASSERT_EQ(requests.size(), 2U);
  // The server's 1 s, not the 10 ms backoff.
  EXPECT_GE(std::chrono::duration<double>(requests[1].at - requests[0].at).count(), 0.95);
  EXPECT_NE(notes(*out.plans).find("1 retry (HTTP 429)"), std::string::npos) << notes(*out.plans);
}

TEST_F(OpenAi, ServerErrorThenSuccess) {
  server_.script("/v1/chat/completions", {ScriptedReply{500, "oops"}, ok(kLeftOfMug)});
  const Outcome out = translate(params());
  ASSERT_TRUE(out.plans) << out.error;
  EXPECT_EQ(out.plans->translator, "openai");
  EXPECT_EQ(chat_requests().size(), 2U);
  EXPECT_NE(notes(*out.plans).find("1 retry (HTTP 500)"), std::string::npos) << notes(*out.plans);
}

TEST_F(OpenAi, PersistentServerErrorStopsAfterMaxRetries) {
  server_.script("/v1/chat/completions", {ScriptedReply{503, R"({"error": {"message": "overloaded"}})"}});
  const Outcome out = translate(without_fallback(params({{"max_retries", "2"}})));
  ASSERT_FALSE(out.plans);
  EXPECT_EQ(chat_requests().size(), 3U);
  EXPECT_NE(out.error.find("HTTP 503"), std::string::npos) << out.error;
  EXPECT_NE(out.error.find("3 attempts"), std::string::npos) << out.error;
  EXPECT_NE(out.error.find("overloaded"), std::string::npos) << out.error;
}

TEST_F(OpenAi, DeadlineCancelsInsteadOfFallingBack) {
  server_.script("/v1/chat/completions", {ScriptedReply{200, completion(kLeftOfMug), {}, 2.0}});
  RunOptions options;
  options.timeout = std::chrono::milliseconds(300);
  const Outcome out = translate(params({{"timeout_s", "10"}}), "put the pen to the left of the mug", options);
  EXPECT_FALSE(out.plans);
  EXPECT_TRUE(out.cancelled) << out.error;
  EXPECT_LT(out.seconds, 1.5);  // the transfer was cut, not waited out
}

TEST_F(OpenAi, BadBaseUrlIsAnInputError) {
  const Outcome out = translate(params_for("127.0.0.1:8080/v1", {}));
  EXPECT_TRUE(out.input_error) << out.error;
  EXPECT_NE(out.error.find("base_url must start with http://"), std::string::npos) << out.error;
}

}  // namespace
}  // namespace gopla::test
