// Layout source `demonstrations`: the human arrangement scenes of an index
// (data/demos/index.yaml), one drawn per sample, with `donors` more drawn as
// crossover partners for the augmenter. All files are read and checked when
// the pipeline is built, so a bad demonstration fails before any sample.
//
//   - id: source
//     kind: layout_source
//     plugin: demonstrations
//     params: { index: ../../data/demos/index.yaml, split: train, donors: 1 }
#include <optional>

#include <yaml-cpp/yaml.h>

#include "gopla/datagen/rng.hpp"
#include "gopla/datagen/stages.hpp"
#include "gopla/kernel/input_limits.hpp"
#include "gopla/kernel/param_binding.hpp"
#include "gopla/kernel/plugin.hpp"

namespace gopla::plugins::demonstrations {

// The stage's parameters, each declared once (gopla/kernel/param_binding.hpp).
struct DemonstrationsOptions {
  std::optional<std::filesystem::path> index;  // unset: gopla's data/demos/index.yaml
  std::string split;
  int donors = 1;
};

const ParamBindings<DemonstrationsOptions>& demonstrations_params() {
  using O = DemonstrationsOptions;
  static const auto bindings =
      ParamBindings<O>()
          .bind(&O::index, ParamSpec::path("index").describe(
                               "the demonstration index; unset: data/demos/index.yaml of gopla"))
          .bind(&O::split, ParamSpec::enumeration("split", {"train", "test", "all"})
                               .def("train")
                               .describe("which demonstrations to draw from"))
          .bind(&O::donors, ParamSpec::integer("donors").def(1).range(0, 8).describe(
                                "further demonstrations drawn per sample as crossover partners"));
  return bindings;
}

class DemonstrationSource final : public datagen::LayoutSource {
 public:
  explicit DemonstrationSource(const StageConfig& config)
      : DemonstrationSource(config, demonstrations_params().read(config.params)) {}

  static PluginDescriptor describe() {
    return demonstrations_params().declare(
        describe_kind("demonstrations", "1.0.0", "human arrangement scenes from a demonstration index"));
  }

  datagen::GeneratedScene generate(const datagen::GenerationJob& job, RunContext& /*ctx*/) override {
    Rng rng(job.stream(datagen::salt_of(id_)));
    datagen::GeneratedScene scene;
    const std::size_t base = rng.below(demos_.size());
    scene.layout = demos_[base];
    scene.layout.source = std::filesystem::path(scene.layout.source).filename().string();
    nlohmann::json donors = nlohmann::json::array();
    for (int k = 0; k < donors_; ++k) {
      std::size_t pick = rng.below(demos_.size());
      if (demos_.size() > 1 && pick == base) pick = (pick + 1 + rng.below(demos_.size() - 1)) % demos_.size();
      scene.donors.push_back(demos_[pick]);
      donors.push_back(std::filesystem::path(demos_[pick].source).filename().string());
    }
    scene.history.push_back({{"stage", id_},
                             {"plugin", "demonstrations"},
                             {"demo", std::filesystem::path(scene.layout.source).filename().string()},
                             {"donors", donors}});
    return scene;
  }

 private:
  DemonstrationSource(const StageConfig& config, const DemonstrationsOptions& o)
      : id_(config.id), donors_(o.donors) {
    const std::filesystem::path index = o.index ? *o.index : datagen::default_demo_index();
    const std::string& split = o.split;
    YAML::Node root;
    try {
      limits::check_file_size(limits::kYamlBytes, index.string());
      root = YAML::LoadFile(index.string());
    } catch (const YAML::BadFile&) {
      throw InputError(index.string() + ": cannot read the demonstration index");
    } catch (const YAML::ParserException& e) {
      throw InputError(index.string() + ":" + std::to_string(e.mark.line + 1) + ":" +
                       std::to_string(e.mark.column + 1) + ": error: invalid YAML: " + e.msg);
    }
    if (!root["demos"] || !root["demos"].IsSequence())
      throw InputError(index.string() +
                       ":1:1: error: a demonstration index needs 'demos: [{file, split}, ...]'");
    for (const YAML::Node& d : root["demos"]) {
      const YAML::Mark m = d.Mark();
      const std::string where = index.string() + ":" + std::to_string(m.line + 1) + ":" +
                                std::to_string(m.column + 1) + ": error: ";
      if (!d.IsMap() || !d["file"] || !d["split"])
        throw InputError(where + "each entry needs 'file' and 'split'");
      if (split != "all" && d["split"].Scalar() != split) continue;
      demos_.push_back(geometry::read_layout(index.parent_path() / d["file"].Scalar()));
    }
    if (demos_.empty())
      throw InputError(index.string() + ": no demonstration of split '" + split + "' in the index");
  }

  std::string id_;
  int donors_ = 1;
  std::vector<geometry::Layout> demos_;
};

}  // namespace gopla::plugins::demonstrations

GOPLA_PLUGIN_LIBRARY(registrar) {
  registrar.add<gopla::plugins::demonstrations::DemonstrationSource>();
}
