// The learned low-level planner g_act (paper §III-D): a conditional diffusion
// model over placement poses (x, y normalised to the scene, cos yaw, sin yaw)
// that predicts the clean pose at each step (x0-prediction, cosine schedule),
// conditioned on the object's PointNet++ feature, the geometry of points drawn
// from the coarse affordance map and the fine affordance at each hypothesis.
// Sampling is strided (DDIM, deterministic) with reconstruction guidance: the
// gradient of a cost over the predicted poses, scaled by the step's variance.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "gopla/nn/checkpoint.hpp"
#include "gopla/types/pose.hpp"

namespace gopla::nn {

struct PoseDiffusionConfig {
  int object_points = 512, object_centers = 32, object_neighbours = 16;
  int affordance_points = 32;   // k_a, drawn from the coarse map
  int scene_neighbours = 16;    // geometry around each of them
  int width = 256, blocks = 3;  // denoiser
  int steps = 100;              // diffusion steps K of training

  [[nodiscard]] nlohmann::json to_json() const;
  static PoseDiffusionConfig from_json(const nlohmann::json& j);  // InputError on a bad field
};

// What one planning call conditions on (support frame).
struct PoseCondition {
  Eigen::Matrix3Xf scene_points;   // the affordance field's points
  Eigen::VectorXf fine, coarse;    // one value per scene point
  Eigen::Matrix3Xf object_points;  // object frame (resampled to config.object_points)
  std::uint64_t seed = 0;          // the draw of the k_a points
};

// Cost and gradient d cost / d (x, y, yaw) of each pose, both sized by the caller.
using PoseGuidance = std::function<void(const PoseBatch& poses, Eigen::ArrayXd& cost,
                                        Eigen::Array<double, Eigen::Dynamic, 3>& gradient)>;

struct SamplingOptions {
  int hypotheses = 80;
  int steps = 10;  // strided steps at inference (of config.steps)
  std::uint64_t seed = 0;
  double guidance_scale = 1;  // multiplies Σ_k ∇J
  double eta = 0;             // DDIM's eta: 0 deterministic steps, 1 the ancestral (DDPM-like) noise
  double max_shift = 0.05;    // metres: one step's guidance moves a pose at most this far (0: no cap)
};

struct SampledPoses {
  PoseBatch poses;  // the final x0 of every hypothesis
  int guided_steps = 0;
};

class PoseDiffusionModel {
 public:
  PoseDiffusionModel(const PoseDiffusionConfig& config, std::uint64_t seed);
  ~PoseDiffusionModel();
  PoseDiffusionModel(PoseDiffusionModel&&) noexcept;
  PoseDiffusionModel& operator=(PoseDiffusionModel&&) noexcept;

  // A checkpoint of `gopla train planner` (errors as AffordanceModel::load).
  static PoseDiffusionModel load(const std::filesystem::path& checkpoint);

  // Samples options.hypotheses poses; with `guidance`, each step's predicted
  // poses are moved by -guidance_scale · Σ_k · ∇_{T^k} J. Same seed, same poses.
  [[nodiscard]] SampledPoses sample(const PoseCondition& condition, const SamplingOptions& options,
                                    const PoseGuidance& guidance = {}) const;

  // Writes the weights with `info` (its model and config fields are set here).
  // Throws Error naming the file when it cannot be written.
  void save(const std::filesystem::path& checkpoint, CheckpointInfo info) const;

  [[nodiscard]] const PoseDiffusionConfig& config() const;
  [[nodiscard]] std::int64_t parameter_count() const;

  struct Impl;
  [[nodiscard]] Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace gopla::nn
