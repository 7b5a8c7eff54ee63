// Refiner `refine_collisions`: the paper's collision refinement (§III-C).
// Each object in collision is pushed out of the others' TSDF by a few NLopt
// gradient steps with the others fixed, a regulariser keeping it near where it
// was; objects still colliding by the exact FCL check are dropped
// (datagen/refinement.hpp). What it found and did goes into the sample.
//
//   - id: refine
//     kind: refiner
//     plugin: refine_collisions
//     params: { steps: 10, passes: 3 }
#include "gopla/datagen/refinement.hpp"
#include "gopla/datagen/stages.hpp"
#include "gopla/kernel/param_binding.hpp"
#include "gopla/kernel/plugin.hpp"

namespace gopla::plugins::refine_collisions {

// The stage's parameters, each declared once (gopla/kernel/param_binding.hpp):
// the refinement's own bound straight to its options, with their defaults.
struct RefineCollisionsOptions {
  datagen::RefinementOptions refinement;
  int min_objects = 3;
};

const ParamBindings<RefineCollisionsOptions>& refine_collisions_params() {
  using R = datagen::RefinementOptions;
  static const auto bindings = [] {
    const R d;
    return ParamBindings<RefineCollisionsOptions>()
        .include(
            &RefineCollisionsOptions::refinement,
            ParamBindings<R>()
                .bind(&R::steps, ParamSpec::integer("steps").def(d.steps).range(1, 200).describe(
                                     "NLopt steps per object and pass"))
                .bind(&R::passes, ParamSpec::integer("passes").def(d.passes).range(1, 20).describe(
                                      "passes over colliding objects"))
                .bind(&R::margin, ParamSpec::real("margin").def(d.margin).range(0, 0.05).describe(
                                      "points pushed this far out (m)"))
                .bind(&R::clearance, ParamSpec::real("clearance")
                                         .def(d.clearance)
                                         .range(0, 0.05)
                                         .describe("exact check: objects closer than this collide (m)"))
                .bind(&R::translation_weight, ParamSpec::real("translation_weight")
                                                  .def(d.translation_weight)
                                                  .at_least(0)
                                                  .describe("regulariser towards the initial position (1/m)"))
                .bind(&R::max_translation, ParamSpec::real("max_translation")
                                               .def(d.max_translation)
                                               .range(0, 1)
                                               .describe("largest move per pass (m)"))
                .bind(&R::max_yaw, ParamSpec::real("max_yaw").def(d.max_yaw).range(0, 3.2).describe(
                                       "largest turn per pass (rad)"))
                .bind(&R::voxel_size, ParamSpec::real("voxel_size")
                                          .def(static_cast<double>(d.voxel_size))
                                          .range(0.001, 0.05)
                                          .describe("TSDF voxel (m)"))
                .bind(&R::truncation, ParamSpec::real("truncation")
                                          .def(static_cast<double>(d.truncation))
                                          .range(0.005, 0.2)
                                          .describe("TSDF truncation (m): the push-out field's reach")))
        .bind(&RefineCollisionsOptions::min_objects,
              ParamSpec::integer("min_objects")
                  .def(3)
                  .range(1, 100)
                  .describe("a scene left with fewer objects is rejected (the sample is retried)"));
  }();
  return bindings;
}

class CollisionRefiner final : public datagen::SceneTransform {
 public:
  explicit CollisionRefiner(const StageConfig& config)
      : CollisionRefiner(config, refine_collisions_params().read(config.params)) {}

  static PluginDescriptor describe() {
    return refine_collisions_params().declare(
        describe_kind(datagen::kinds::kRefiner, "refine_collisions", "1.0.0",
                      "TSDF push-out of colliding objects (NLopt), exact FCL check, drops"));
  }

  datagen::GeneratedScene transform(const datagen::GenerationJob& /*job*/, datagen::GeneratedScene scene,
                                    RunContext& /*ctx*/) override {
    const datagen::RefinementResult result = datagen::refine_collisions(scene.layout, options_);
    const datagen::RefinementReport& r = result.report;
    scene.refinement = {{"objects_before", scene.layout.objects.size()},
                        {"objects_after", result.layout.objects.size()},
                        {"colliding_before", r.colliding_before},
                        {"off_support_before", r.off_support_before},
                        {"colliding_after_passes", r.colliding_after},
                        {"moved", r.moved},
                        {"dropped", r.dropped},
                        {"optimisations", r.optimisations},
                        {"iterations", r.iterations},
                        {"passes", r.passes}};
    scene.history.push_back({{"stage", id_},
                             {"plugin", "refine_collisions"},
                             {"colliding_before", r.colliding_before.size()},
                             {"moved", r.moved.size()},
                             {"dropped", r.dropped.size()}});
    if (static_cast<int>(result.layout.objects.size()) < min_objects_)
      throw InfeasibleError("too_few_objects", id_ + ": only " +
                                                   std::to_string(result.layout.objects.size()) +
                                                   " objects left after refinement (min_objects " +
                                                   std::to_string(min_objects_) + ")");
    scene.layout = result.layout;
    return scene;
  }

 private:
  CollisionRefiner(const StageConfig& config, const RefineCollisionsOptions& o)
      : id_(config.id), options_(o.refinement), min_objects_(o.min_objects) {}

  std::string id_;
  datagen::RefinementOptions options_;
  int min_objects_ = 3;
};

}  // namespace gopla::plugins::refine_collisions

GOPLA_PLUGIN_LIBRARY(registrar) {
  registrar.add<gopla::plugins::refine_collisions::CollisionRefiner>();
}
