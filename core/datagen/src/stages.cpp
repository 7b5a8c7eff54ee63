// The data-generation stage kinds: their descriptors (ports) and the typed run() glue.
#include "gopla/datagen/stages.hpp"

#include "gopla/kernel/error.hpp"

namespace gopla::datagen {

std::pair<double, double> min_max(const StageConfig& config, const std::string& name,
                                  const std::vector<double>& v) {
  if (v.size() != 2 || !(v[0] <= v[1]))
    throw InputError("stage '" + config.id + "' (" + config.plugin + "): '" + name +
                     "' must be [min, max] with min <= max");
  return {v[0], v[1]};
}

LayoutSource::~LayoutSource() = default;
SceneTransform::~SceneTransform() = default;
Labeller::~Labeller() = default;

PluginDescriptor LayoutSource::describe_kind(std::string name, std::string version, std::string doc) {
  return describe_plugin(kinds::kLayoutSource, std::move(name), std::move(version), std::move(doc))
      .caller_input(typed_port<GenerationJob>("job", "the sample to make: index and seed"))
      .output(typed_port<GeneratedScene>("scene", "the scene's layout (and crossover donors)"));
}

void LayoutSource::run(StageIO& io, RunContext& ctx) {
  io.output("scene", generate(io.input<GenerationJob>("job"), ctx));
}

PluginDescriptor SceneTransform::describe_kind(std::string kind, std::string name, std::string version,
                                               std::string doc) {
  return describe_plugin(std::move(kind), std::move(name), std::move(version), std::move(doc))
      .caller_input(typed_port<GenerationJob>("job", "the sample to make: index and seed"))
      .input(typed_port<GeneratedScene>("scene", "the scene so far"))
      .output(typed_port<GeneratedScene>("scene", "the changed scene"));
}

void SceneTransform::run(StageIO& io, RunContext& ctx) {
  io.output("scene", transform(io.input<GenerationJob>("job"), io.input<GeneratedScene>("scene"), ctx));
}

PluginDescriptor Labeller::describe_kind(std::string name, std::string version, std::string doc) {
  return describe_plugin(kinds::kLabeller, std::move(name), std::move(version), std::move(doc))
      .caller_input(typed_port<GenerationJob>("job", "the sample to make: index and seed"))
      .input(typed_port<GeneratedScene>("scene", "the final scene"))
      .output(typed_port<GeneratedSample>("sample", "the labelled sample"));
}

void Labeller::run(StageIO& io, RunContext& ctx) {
  io.output("sample", label(io.input<GenerationJob>("job"), io.input<GeneratedScene>("scene"), ctx));
}

}  // namespace gopla::datagen
