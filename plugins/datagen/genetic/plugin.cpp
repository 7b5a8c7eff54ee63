// Augmenter `genetic`: the paper's crossover and mutation of scene graphs
// (§III-C). The scene's graph is crossed with each donor's in turn (a
// category-matched edge pair swaps subtrees with probability p_c; the child
// that keeps the scene's table is kept), then each object mutates with
// probability p_m into a functionally similar category (s_f > tau_p),
// its size resampled. Objects pushed off the table or into each other are the
// refiner's to fix.
//
//   - id: augment
//     kind: augmenter
//     plugin: genetic
//     params: { crossover_probability: 0.5, mutation_probability: 0.1, tau_p: 0.75 }
#include "gopla/datagen/crossover.hpp"
#include "gopla/datagen/mutation.hpp"
#include "gopla/datagen/scene_graph.hpp"
#include "gopla/datagen/stages.hpp"
#include "gopla/kernel/param_binding.hpp"
#include "gopla/kernel/plugin.hpp"

namespace gopla::plugins::genetic {

// The stage's parameters, each declared once (gopla/kernel/param_binding.hpp),
// bound straight to the fields of the crossover's and the mutation's options.
struct GeneticOptions {
  datagen::CrossoverOptions crossover;
  datagen::MutationOptions mutation;
};

const ParamBindings<GeneticOptions>& genetic_params() {
  using C = datagen::CrossoverOptions;
  using M = datagen::MutationOptions;
  static const auto bindings =
      ParamBindings<GeneticOptions>()
          .include(
              &GeneticOptions::crossover,
              ParamBindings<C>()
                  .bind(
                      &C::probability,
                      ParamSpec::real("crossover_probability").def(0.5).range(0, 1).describe("p_c per donor"))
                  .bind(&C::keep_receiving_offset,
                        ParamSpec::boolean("keep_receiving_offset")
                            .def(false)
                            .describe("the received subtree sits where the replaced one was")))
          .include(
              &GeneticOptions::mutation,
              ParamBindings<M>()
                  .bind(
                      &M::probability,
                      ParamSpec::real("mutation_probability").def(0.1).range(0, 1).describe("p_m per object"))
                  .bind(&M::tau_p, ParamSpec::real("tau_p").def(0.75).range(0, 1).describe(
                                       "functional similarity a mutation must exceed (WordNet Wu-Palmer)"))
                  .bind(&M::library,
                        ParamSpec::list("library", ParamType::String)
                            .def(ValueList{})
                            .describe("categories objects may mutate into; empty: every category")));
  return bindings;
}

class GeneticAugmenter final : public datagen::SceneTransform {
 public:
  explicit GeneticAugmenter(const StageConfig& config)
      : GeneticAugmenter(config, genetic_params().read(config.params)) {}

  static PluginDescriptor describe() {
    return genetic_params().declare(describe_kind(
        datagen::kinds::kAugmenter, "genetic", "1.0.0",
        "crossover of category-matched scene-graph subtrees, mutation by functional similarity"));
  }

  datagen::GeneratedScene transform(const datagen::GenerationJob& job, datagen::GeneratedScene scene,
                                    RunContext& /*ctx*/) override {
    Rng rng(job.stream(datagen::salt_of(id_)));
    datagen::SceneGraph graph = datagen::build_scene_graph(scene.layout);
    nlohmann::json swaps = nlohmann::json::array();
    for (const geometry::Layout& donor : scene.donors) {
      const datagen::CrossoverResult result =
          crossover(graph, datagen::build_scene_graph(donor), rng, crossover_);
      if (!result.swap) continue;
      graph = result.first;
      swaps.push_back({{"donor", std::filesystem::path(donor.source).filename().string()},
                       {"edge", result.swap->parent_category + " -> " + result.swap->child_category},
                       {"given", result.swap->moved_from_first.size()},
                       {"received", result.swap->moved_from_second.size()}});
    }
    const std::vector<datagen::MutationRecord> mutations = mutate(graph, table_, rng, mutation_);
    nlohmann::json mutated = nlohmann::json::array();
    for (const datagen::MutationRecord& m : mutations)
      mutated.push_back({{"id", m.id}, {"from", m.from}, {"to", m.to}, {"similarity", m.similarity}});
    const std::string source = scene.layout.source;
    scene.layout = datagen::layout_from_graph(graph);
    scene.layout.source = source;
    scene.donors.clear();
    scene.history.push_back({{"stage", id_},
                             {"plugin", "genetic"},
                             {"crossovers", swaps},
                             {"mutations", mutated},
                             {"objects", scene.layout.objects.size()}});
    return scene;
  }

 private:
  GeneticAugmenter(const StageConfig& config, GeneticOptions o)
      : id_(config.id),
        table_(geometry::CategoryTable::load(geometry::CategoryTable::default_file())),
        crossover_(o.crossover),
        mutation_(std::move(o.mutation)) {
    for (const std::string& name : mutation_.library)
      if (table_.find(name) == nullptr)
        throw InputError(id_ + ": library category '" + name + "' is not in " +
                         geometry::CategoryTable::default_file().filename().string());
  }

  std::string id_;
  geometry::CategoryTable table_;
  datagen::CrossoverOptions crossover_;
  datagen::MutationOptions mutation_;
};

}  // namespace gopla::plugins::genetic

GOPLA_PLUGIN_LIBRARY(registrar) {
  registrar.add<gopla::plugins::genetic::GeneticAugmenter>();
}
