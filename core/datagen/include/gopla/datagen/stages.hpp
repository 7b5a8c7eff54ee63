// The stage kinds of a data-generation pipeline (GOPLA §III-C), in the order
// pipelines/datagen/gopla.yaml chains them:
//
//   layout_source  job -> scene          demonstrations, random clutter, ...
//   augmenter      job, scene -> scene   crossover and mutation of scene graphs
//   asset_sampler  job, scene -> scene   meshes and per-instance colour variation
//   refiner        job, scene -> scene   collision refinement, drops
//   camera_sampler job, scene -> scene   where the camera looks from
//   labeller       job, scene -> sample  object to place, render, labels
//
// A stage that cannot make this job's sample from its scene (nothing left to
// place, too few objects after refinement) throws InfeasibleError: `gopla
// datagen` retries the job with its next attempt seed. InputError means the
// configuration or the input files are wrong, and stops the run.
//
// Every kind but the source and the labeller is optional: an ablation removes
// it (`extends:` + `remove:`), and the implicit wiring (nearest earlier stage
// with the port's type) joins its neighbours.
#pragma once

#include <string>
#include <utility>

#include "gopla/datagen/generation.hpp"
#include "gopla/kernel/stage.hpp"

namespace gopla::datagen::kinds {

inline constexpr const char* kLayoutSource = "layout_source";
inline constexpr const char* kAugmenter = "augmenter";
inline constexpr const char* kAssetSampler = "asset_sampler";
inline constexpr const char* kRefiner = "refiner";
inline constexpr const char* kCameraSampler = "camera_sampler";
inline constexpr const char* kLabeller = "labeller";

}  // namespace gopla::datagen::kinds

namespace gopla::datagen {

// Makes the scene of a job.
class LayoutSource : public Stage {
 public:
  ~LayoutSource() override;
  // in `job`, out `scene`.
  static PluginDescriptor describe_kind(std::string name, std::string version, std::string doc);
  virtual GeneratedScene generate(const GenerationJob& job, RunContext& ctx) = 0;

 private:
  void run(StageIO& io, RunContext& ctx) final;
};

// Changes a scene: augmenters, asset samplers, refiners, camera samplers.
class SceneTransform : public Stage {
 public:
  ~SceneTransform() override;
  // `kind` is one of kinds::kAugmenter, kAssetSampler, kRefiner, kCameraSampler; in `job`, `scene`, out
  // `scene`.
  static PluginDescriptor describe_kind(std::string kind, std::string name, std::string version,
                                        std::string doc);
  virtual GeneratedScene transform(const GenerationJob& job, GeneratedScene scene, RunContext& ctx) = 0;

 private:
  void run(StageIO& io, RunContext& ctx) final;
};

// Turns the final scene into a labelled sample.
class Labeller : public Stage {
 public:
  ~Labeller() override;
  // in `job`, `scene`, out `sample`.
  static PluginDescriptor describe_kind(std::string name, std::string version, std::string doc);
  virtual GeneratedSample label(const GenerationJob& job, const GeneratedScene& scene, RunContext& ctx) = 0;

 private:
  void run(StageIO& io, RunContext& ctx) final;
};

// The `[min, max]` list parameter `name` of a data stage (distances, angles,
// sizes) as a pair; InputError naming the stage and parameter unless `value`
// has two numbers, min <= max.
[[nodiscard]] std::pair<double, double> min_max(const StageConfig& config, const std::string& name,
                                                const std::vector<double>& value);

}  // namespace gopla::datagen
