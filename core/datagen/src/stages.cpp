// The data-generation stage kinds: their descriptors (ports) and the typed run() glue.
#include "gopla/datagen/stages.hpp"

namespace gopla::datagen {

namespace {

PluginDescriptor base(std::string kind, std::string name, std::string version, std::string doc) {
  PluginDescriptor d;
  d.kind = std::move(kind);
  d.name = std::move(name);
  d.version = std::move(version);
  d.doc = std::move(doc);
  return d;
}

template <typename T>
PortSpec port(const char* name, const char* doc) {
  return PortSpec{name, std::string(PayloadTraits<T>::name), true, doc};
}

}  // namespace

LayoutSource::~LayoutSource() = default;
SceneTransform::~SceneTransform() = default;
Labeller::~Labeller() = default;

PluginDescriptor LayoutSource::describe_kind(std::string name, std::string version, std::string doc) {
  return base(kinds::kLayoutSource, std::move(name), std::move(version), std::move(doc))
      .input(port<GenerationJob>("job", "the sample to make: index and seed"))
      .output(port<GeneratedScene>("scene", "the scene's layout (and crossover donors)"));
}

void LayoutSource::run(StageIO& io, RunContext& ctx) {
  io.output("scene", generate(io.input<GenerationJob>("job"), ctx));
}

PluginDescriptor SceneTransform::describe_kind(std::string kind, std::string name, std::string version,
                                               std::string doc) {
  return base(std::move(kind), std::move(name), std::move(version), std::move(doc))
      .input(port<GenerationJob>("job", "the sample to make: index and seed"))
      .input(port<GeneratedScene>("scene", "the scene so far"))
      .output(port<GeneratedScene>("scene", "the changed scene"));
}

void SceneTransform::run(StageIO& io, RunContext& ctx) {
  io.output("scene", transform(io.input<GenerationJob>("job"), io.input<GeneratedScene>("scene"), ctx));
}

PluginDescriptor Labeller::describe_kind(std::string name, std::string version, std::string doc) {
  return base(kinds::kLabeller, std::move(name), std::move(version), std::move(doc))
      .input(port<GenerationJob>("job", "the sample to make: index and seed"))
      .input(port<GeneratedScene>("scene", "the final scene"))
      .output(port<GeneratedSample>("sample", "the labelled sample"));
}

void Labeller::run(StageIO& io, RunContext& ctx) {
  io.output("sample", label(io.input<GenerationJob>("job"), io.input<GeneratedScene>("scene"), ctx));
}

}  // namespace gopla::datagen
