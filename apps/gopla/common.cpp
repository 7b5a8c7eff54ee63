#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "app.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/kernel/install_paths.hpp"
#include "gopla/kernel/plugin_loader.hpp"

namespace gopla::app {

void load_plugins(Registry& registry, const GlobalOptions& options) {
  PluginLoader loader(registry, [&](const std::string& message) {
    if (!options.quiet) spdlog::warn("{}", message);
  });
  std::vector<std::filesystem::path> extra(options.plugin_paths.begin(), options.plugin_paths.end());
  loader.load_search_path(extra);
  spdlog::debug("{} plugins from {} libraries", registry.all().size(), loader.loaded().size());
}

std::vector<Override> overrides_from(const std::vector<std::string>& sets) {
  std::vector<Override> out;
  for (std::size_t i = 0; i < sets.size(); ++i) out.push_back({sets[i], static_cast<int>(i) + 1});
  return out;
}

CLI::Option* add_timeout_option(CLI::App* command, long& timeout_ms, const std::string& what) {
  // An explicit range: CLI::NonNegativeNumber's message prints DBL_MAX in full,
  // and a huge value overflowed the deadline into the past.
  return command
      ->add_option("--timeout-ms", timeout_ms,
                   "cancel " + what + " after this many milliseconds (0: no timeout; at most 30 days)")
      ->check(CLI::Range(0L, kMaxTimeoutMs, "0 to 2592000000 (30 days)"));
}

CLI::Validator pipeline_file() {
  return CLI::Validator(
      [](std::string& value) {
        try {
          value = install::find_pipeline(value).string();
          return std::string();
        } catch (const InputError& e) {
          return std::string(e.what());
        }
      },
      "PIPELINE", "pipeline file or name");
}

}  // namespace gopla::app
