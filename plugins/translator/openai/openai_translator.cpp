#include "openai_translator.hpp"

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>

#include "gopla/http/encoding.hpp"
#include "gopla/http/redact.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/kernel/param_binding.hpp"
#include "gopla/types/scene.hpp"
#include "prompt.hpp"
#include "reference_image.hpp"
#include "reply.hpp"
#include "set_of_mark.hpp"

namespace gopla::plugins::openai {

namespace {

constexpr const char* kName = "openai";

// The model answered, but twice not as asked.
class InvalidReply : public Error {
 public:
  using Error::Error;
};

std::string key_from_environment(const std::string& variable) {
  if (variable.empty()) return {};
  const char* value = std::getenv(variable.c_str());
  return value == nullptr ? std::string() : std::string(value);
}

// The HTTP exchange's parameters, the first of the translator's.
const ParamBindings<ChatSettings>& chat_params() {
  using C = ChatSettings;
  static const auto bindings =
      ParamBindings<C>()
          .bind(&C::base_url,
                ParamSpec::string("base_url")
                    .def("https://api.openai.com/v1")
                    .describe(
                        "server root; POST {base_url}/chat/completions (Ollama: http://127.0.0.1:11434/v1)"))
          .bind(&C::model,
                ParamSpec::string("model").def("gpt-4o").describe("model name as the server knows it"))
          .bind(&C::api_key_env,
                ParamSpec::string("api_key_env")
                    .def("OPENAI_API_KEY")
                    .describe("NAME of the environment variable holding the API key (never the key itself); "
                              "unset or empty: no Authorization header (local servers)"))
          .bind(&C::timeout_s, ParamSpec::real("timeout_s")
                                   .def(60.0)
                                   .range(0.05, 3600.0)
                                   .describe("s: limit of one HTTP exchange, connection included"))
          .bind_with<int>(
              ParamSpec::integer("max_retries")
                  .def(2)
                  .range(0, 10)
                  .describe("retries after 429, 5xx, a timeout or a refused connection (401/403: none)"),
              [](C& c, int v) { c.retry.max_retries = v; })
          .bind_with<double>(
              ParamSpec::real("backoff_s")
                  .def(1.0)
                  .range(0.0, 600.0)
                  .describe(
                      "s: first wait before a retry, doubled each time (a Retry-After header overrides it)"),
              [](C& c, double v) { c.retry.backoff_s = v; })
          .bind_with<double>(ParamSpec::real("max_retry_after_s")
                                 .def(30.0)
                                 .range(0.0, 3600.0)
                                 .describe("s: a longer Retry-After is cut to this"),
                             [](C& c, double v) { c.retry.max_retry_after_s = v; })
          .bind(&C::temperature,
                ParamSpec::real("temperature").def(0.0).range(0.0, 2.0).describe("sampling temperature"))
          .bind(&C::max_tokens, ParamSpec::integer("max_tokens")
                                    .def(512)
                                    .range(16, 65536)
                                    .describe("limit of the reply's length"));
  return bindings;
}

}  // namespace

// The translator's parameters, each declared once (gopla/kernel/param_binding.hpp).
struct OpenAiOptions {
  ChatSettings chat;  // all but api_key, which comes from the variable api_key_env names
  int max_plans = 0;
  bool json_schema = false;
  bool send_image = false;
  int image_max_side = 0;
  std::optional<std::filesystem::path> reference;
};

namespace {

const ParamBindings<OpenAiOptions>& openai_params() {
  using O = OpenAiOptions;
  static const auto bindings =
      ParamBindings<O>()
          .include(&O::chat, chat_params())
          .bind(&O::max_plans, ParamSpec::integer("max_plans")
                                   .def(3)
                                   .range(1, 16)
                                   .describe("a reply may hold 1 to this many plans"))
          .bind(&O::json_schema,
                ParamSpec::boolean("json_schema")
                    .def(true)
                    .describe("ask for response_format json_schema (OpenAI, vLLM, Ollama, llama.cpp); false: "
                              "the schema goes into the prompt"))
          .bind(
              &O::send_image,
              ParamSpec::boolean("send_image")
                  .def(true)
                  .describe("send the set-of-mark image (false for text-only models: the object list only)"))
          .bind(&O::image_max_side,
                ParamSpec::integer("image_max_side")
                    .def(1024)
                    .range(64, 8192)
                    .describe("px: the image is scaled down to at most this on its longer side"))
          .bind(&O::reference,
                ParamSpec::path("reference")
                    .describe("a reference arrangement to copy (image file, or scene folder with rgb.png) "
                              "when the request has none (its reference wins): sent as a second picture; "
                              "the instruction may then be empty"));
  return bindings;
}

}  // namespace

OpenAiTranslator::OpenAiTranslator(const StageConfig& config)
    : OpenAiTranslator(config, openai_params().read(config.params)) {}

OpenAiTranslator::OpenAiTranslator(const StageConfig& config, OpenAiOptions o)
    : chat_(std::move(o.chat)),
      max_plans_(o.max_plans),
      json_schema_(o.json_schema),
      send_image_(o.send_image),
      image_max_side_(o.image_max_side),
      fallback_(config.nested_stage<Translator>("fallback")) {
  for (const NestedBinding& n : config.nested)
    if (n.slot == "fallback") fallback_name_ = n.plugin;
  if (o.reference) reference_ = load_reference_image(*o.reference, image_max_side_);
  chat_.api_key = key_from_environment(chat_.api_key_env);
  if (chat_.base_url.rfind("http://", 0) != 0 && chat_.base_url.rfind("https://", 0) != 0)
    throw InputError("openai: base_url must start with http:// or https:// (got '" +
                     http::redact(chat_.base_url, chat_.api_key) + "')");
  if (chat_.model.empty()) throw InputError("openai: model is empty");
}

OpenAiTranslator::~OpenAiTranslator() = default;

PluginDescriptor OpenAiTranslator::describe() {
  return openai_params()
      .declare(
          describe_kind(kName, "1.0.0",
                        "instruction + set-of-mark image -> plans by an OpenAI-compatible multimodal LLM "
                        "(hosted, Ollama, vLLM, llama.cpp), with a fallback translator"))
      .nested_slot({"fallback", kinds::kTranslator, "rule_based",
                    "the translator used when the model fails (the failure goes into the plans' notes); "
                    "none: the stage fails"});
}

Plans OpenAiTranslator::ask_model(const TranslatorInputs& in, RunContext& ctx) {
  const Detections& detections = in.detections;
  const RgbImage* rgb =
      detections.scene && !detections.scene->frame.rgb.empty() ? &detections.scene->frame.rgb : nullptr;
  const bool with_image = send_image_ && rgb != nullptr;
  std::vector<std::string> notes;
  if (send_image_ && rgb == nullptr)
    notes.emplace_back("openai: no image sent (the detections carry no RGB frame)");

  nlohmann::json user;
  if (with_image) {
    const std::string url = http::png_data_url(set_of_mark_image(*rgb, detections, image_max_side_));
    user = nlohmann::json::array({{{"type", "text"}, {"text", user_text(in.request, detections, true)}},
                                  {{"type", "image_url"}, {"image_url", {{"url", url}}}}});
  } else {
    user = user_text(in.request, detections, false);
  }
  // The request's reference wins over the configured one; it is read on each run, as the request's files are.
  const std::optional<RgbImage> requested =
      in.request.reference.empty()
          ? std::nullopt
          : std::optional(load_reference_image(in.request.reference, image_max_side_));
  if (const RgbImage* reference = requested ? &*requested : reference_ ? &*reference_ : nullptr) {
    if (!user.is_array())
      user = nlohmann::json::array({{{"type", "text"}, {"text", user.get<std::string>()}}});
    user.push_back({{"type", "text"}, {"text", reference_text()}});
    user.push_back({{"type", "image_url"}, {"image_url", {{"url", http::png_data_url(*reference)}}}});
  }
  nlohmann::json messages = nlohmann::json::array(
      {{{"role", "system"}, {"content", system_prompt(detections, max_plans_, !json_schema_)}},
       {{"role", "user"}, {"content", user}}});
  nlohmann::json format;
  if (json_schema_) {
    format = {{"type", "json_schema"},
              {"json_schema",
               {{"name", "placement_plans"},
                {"strict", true},
                {"schema", plans_schema(detections, max_plans_, true)}}}};
  }
  const auto should_stop = [&ctx] { return ctx.should_stop(); };

  ChatReply reply = chat(chat_, messages, format, should_stop);
  if (const std::string r = describe_retries(reply.attempts); !r.empty()) notes.push_back("openai: " + r);
  ReplyCheck check = read_reply(reply.content, detections, max_plans_);
  if (!check.ok()) {
    // One repair request, quoting the problem; the conversation so far goes with it.
    const std::string first_error = check.error;
    messages.push_back({{"role", "assistant"}, {"content", reply.content}});
    messages.push_back({{"role", "user"}, {"content", repair_text(first_error)}});
    ctx.check();
    reply = chat(chat_, messages, format, should_stop);
    if (const std::string r = describe_retries(reply.attempts); !r.empty())
      notes.push_back("openai: repair request: " + r);
    check = read_reply(reply.content, detections, max_plans_);
    if (!check.ok())
      throw InvalidReply("the model's reply was invalid (" + first_error + ") and so was its repair (" +
                         check.error + ")");
    notes.push_back("openai: the first reply was invalid (" + first_error + "); the repair request fixed it");
  }
  Plans plans = std::move(check.plans);
  plans.translator = kName;
  plans.notes = std::move(notes);
  return plans;
}

Plans OpenAiTranslator::fall_back(const TranslatorInputs& in, RunContext& ctx, const std::string& failure) {
  const std::string why = "openai: model " + chat_.model + " failed: " + failure;
  try {
    Plans plans = fallback_->translate(in, ctx);
    plans.notes.insert(plans.notes.begin(), why + "; plans from the fallback translator " + fallback_name_);
    return plans;
  } catch (const CancelledError&) {
    throw;
  } catch (const InfeasibleError& e) {
    throw InfeasibleError(e.reason(), why + "; the fallback " + fallback_name_ + ": " + e.what());
  } catch (const InputError& e) {
    throw InputError(why + "; the fallback " + fallback_name_ + ": " + e.what());
  }
}

Plans OpenAiTranslator::translate(const TranslatorInputs& in, RunContext& ctx) {
  if (in.detections.items.empty())
    throw InfeasibleError("anchor_not_found",
                          "openai: the scene has no detected objects to anchor a plan to");
  std::string failure;
  bool auth = false;
  try {
    return ask_model(in, ctx);
  } catch (const ChatFailure& e) {
    failure = http::redact(e.what(), chat_.api_key);
    auth = e.auth();
  } catch (const InvalidReply& e) {
    failure = http::redact(e.what(), chat_.api_key);
  }
  ctx.check();  // a cancelled run ends here, not in the fallback
  if (!fallback_) {
    if (auth) throw InputError("openai: " + failure);
    throw Error("openai: model " + chat_.model + " failed: " + failure);
  }
  return fall_back(in, ctx, failure);
}

}  // namespace gopla::plugins::openai
