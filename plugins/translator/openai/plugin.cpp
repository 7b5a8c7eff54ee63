// Translator `openai`: the plugin library's entry point.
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
//     fallback: rule_based           # a nested translator (or { plugin: NAME, params: {...} }); none: fail
//
// The request's reference (Request::reference) wins over the `reference` parameter.
// See docs/llm.md.
#include "gopla/kernel/plugin.hpp"

#include "openai_translator.hpp"

GOPLA_PLUGIN_LIBRARY(registrar) {
  registrar.add<gopla::plugins::openai::OpenAiTranslator>();
}
