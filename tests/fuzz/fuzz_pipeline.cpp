// libFuzzer target: arbitrary bytes as pipeline YAML, validated against an
// in-process registry of the fixture plugins (no dlopen). Validation must
// never crash, hang or throw: it reports every problem as a diagnostic.
//
// Lines "#set STAGE.PARAM=VALUE" (YAML comments) also become --set overrides,
// so that the override parser is fuzzed with the same input.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "gopla/kernel/pipeline.hpp"
#include "gopla_test/fixture_plugins.hpp"

namespace {

const gopla::Registry& registry() {
  static const gopla::Registry instance = gopla_test::fixture_registry();
  return instance;
}

std::vector<gopla::Override> overrides(std::string_view text) {
  constexpr std::string_view kPrefix = "#set ";
  std::vector<gopla::Override> out;
  int index = 1;
  for (std::size_t start = 0; start < text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(start, end - start);
    if (line.substr(0, kPrefix.size()) == kPrefix) {
      out.push_back({std::string(line.substr(kPrefix.size())), index++});
    }
    start = end + 1;
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // `extends:` reads files. The working directory is an empty folder; keep the
  // fuzzer away from the machine's special files (/proc/kcore is "regular").
  for (const char* special : {"/proc", "/sys", "/dev"}) {
    if (text.find(special) != std::string::npos) return -1;  // not added to the corpus
  }
  // Proves that a crash fails the ctest run (see fuzz_pipeline_yaml_self_test).
  if (std::getenv("GOPLA_FUZZ_SELF_TEST") != nullptr && text.rfind("gopla-fuzz-self-test", 0) == 0) {
    __builtin_trap();
  }
  gopla::LoadOptions options;
  options.overrides = overrides(text);
  const gopla::Diagnostics diagnostics =
      gopla::Pipeline::validate_string(registry(), text, "fuzz.yaml", options);
  for (const auto& d : diagnostics.items()) {
    // Every diagnostic says something and renders as FILE:LINE:COL: error: MESSAGE.
    if (d.message.empty() || d.where.file.empty()) __builtin_trap();
    if (d.str().find(": error: ") == std::string::npos && d.severity == gopla::Severity::Error)
      __builtin_trap();
  }
  return 0;
}
