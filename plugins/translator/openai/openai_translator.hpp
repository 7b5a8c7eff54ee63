// Translator over an OpenAI-compatible Chat Completions server (a hosted API,
// Ollama, vLLM, llama.cpp's server): the instruction and the set-of-mark
// image in, validated plans out; an invalid reply gets one repair request,
// then the fallback translator takes over with the failure in Plans::notes.
// The plugin's YAML stanza is at the top of plugin.cpp.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "chat.hpp"
#include "gopla/stages/translator.hpp"
#include "gopla/types/image.hpp"

namespace gopla::plugins::openai {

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
  std::optional<RgbImage> reference_;     // the arrangement to copy, when `reference` is set
  std::shared_ptr<Translator> fallback_;  // the nested stage `fallback`; null: none
  std::string fallback_name_;             // its plugin
};

}  // namespace gopla::plugins::openai
