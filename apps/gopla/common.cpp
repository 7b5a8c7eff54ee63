#include <spdlog/spdlog.h>

#include "app.hpp"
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

}  // namespace gopla::app
