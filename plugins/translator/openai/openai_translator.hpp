// Translator over an OpenAI-compatible Chat Completions server (a hosted API,
// Ollama, vLLM, llama.cpp's server): the instruction and the set-of-mark
// image in, validated plans out; an invalid reply gets one repair request,
// then the fallback translator takes over with the failure in Plans::notes.
//
//   - id: translate
//     kind: translator
//     plugin: openai
//     params:
//       base_url: https://api.openai.com/v1   # or http://127.0.0.1:11434/v1 (Ollama), ...
//       model: gpt-4o
//       api_key_env: OPENAI_API_KEY  # the NAME of the variable holding the key; unset: no key
//       timeout_s: 60
//       max_retries: 2               # 429, 5xx, timeouts, refused connections; 401/403 never
//       temperature: 0
//       max_plans: 3
//       json_schema: true            # response_format json_schema; false: the schema in the prompt
//       fallback: rule_based         # or none: fail instead
//
// See docs/llm.md.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "chat.hpp"
#include "gopla/stages/translator.hpp"
#include "gopla/types/image.hpp"

namespace gopla::openai {

struct OpenAiOptions;  // its parameters, in the .cpp

class OpenAiTranslator final : public Translator {
 public:
  explicit OpenAiTranslator(const StageConfig& config);
  ~OpenAiTranslator() override;

  static PluginDescriptor describe();

  Plans translate(const TranslatorInputs& in, RunContext& ctx) override;

 private:
  OpenAiTranslator(const StageConfig& config, OpenAiOptions o);

  // Plans from the model, or ChatFailure / InvalidReply thrown.
  Plans ask_model(const TranslatorInputs& in, RunContext& ctx);
  Plans fall_back(const TranslatorInputs& in, RunContext& ctx, const std::string& failure);

  ChatSettings chat_;
  int max_plans_;
  bool json_schema_;
  bool send_image_;
  int image_max_side_;
  std::optional<RgbImage> reference_;  // the arrangement to copy, when `reference` is set
  std::string fallback_name_;
  std::unique_ptr<Translator> fallback_;
};

}  // namespace gopla::openai
