#include "dataset_support.hpp"

#include <unistd.h>

#include <fstream>
#include <sstream>

#include "gopla/kernel/plugin_loader.hpp"

namespace gopla_testing {

const gopla::Registry& datagen_registry() {
  static const gopla::Registry registry = [] {
    gopla::Registry r;
    gopla::PluginLoader(r).load_search_path({GOPLA_PLUGIN_DIR});
    return r;
  }();
  return registry;
}

fs::path scratch_dir(const std::string& name) {
  static const fs::path root = [] {
    fs::path p = fs::temp_directory_path() / ("gopla-datagen-test-" + std::to_string(::getpid()));
    fs::remove_all(p);
    fs::create_directories(p);
    std::atexit([] {
      fs::remove_all(fs::temp_directory_path() / ("gopla-datagen-test-" + std::to_string(::getpid())));
    });
    return p;
  }();
  const fs::path dir = root / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

fs::path datagen_pipeline(const std::string& name) {
  return fs::path(GOPLA_SOURCE_DIR) / "pipelines/datagen" / name;
}

gopla::datagen::DatasetOptions small_run(const std::string& pipeline, const fs::path& out,
                                         std::uint64_t samples) {
  gopla::datagen::DatasetOptions o;
  o.pipeline = datagen_pipeline(pipeline);
  o.out = out;
  o.samples = samples;
  o.seed = 7;
  return o;
}

const fs::path& reference_dataset() {
  static const fs::path dir = [] {
    const fs::path out = scratch_dir("reference");
    gopla::datagen::generate_dataset(datagen_registry(), small_run("gopla.yaml", out, 6));
    return out;
  }();
  return dir;
}

std::map<std::string, std::string> tree_contents(const fs::path& root) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (!e.is_regular_file()) continue;
    std::ifstream in(e.path(), std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    out[fs::relative(e.path(), root).string()] = s.str();
  }
  return out;
}

}  // namespace gopla_testing
