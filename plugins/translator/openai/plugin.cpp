// The entry point of the openai plugin library.
#include "gopla/kernel/plugin.hpp"

#include "openai_translator.hpp"

GOPLA_PLUGIN_LIBRARY(registrar) {
  registrar.add<gopla::openai::OpenAiTranslator>();
}
