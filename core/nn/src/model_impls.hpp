// The insides of the public model classes, shared with the training loop.
#pragma once

#include <memory>

#include "affordance_net.hpp"
#include "diffusion.hpp"
#include "gopla/nn/affordance_model.hpp"
#include "gopla/nn/category_features.hpp"
#include "gopla/nn/pose_diffusion.hpp"
#include "gopla/nn/recogniser.hpp"
#include "pose_net.hpp"
#include "recogniser_net.hpp"

namespace gopla::nn {

[[nodiscard]] inline std::int64_t count_parameters(torch::nn::Module& module) {
  std::int64_t n = 0;
  for (const auto& p : module.parameters()) n += p.numel();
  return n;
}

struct AffordanceModel::Impl {
  Impl(const AffordanceModelConfig& config, std::uint64_t seed);
  std::vector<Eigen::VectorXf> predict(const AffordanceQuery& query);

  AffordanceModelConfig config;
  AffordanceNet net{nullptr};
  std::unique_ptr<CategoryFeatures> categories;  // the config's basis
};

struct PoseDiffusionModel::Impl {
  Impl(const PoseDiffusionConfig& config, std::uint64_t seed);
  SampledPoses sample(const PoseCondition& condition, const SamplingOptions& options,
                      const PoseGuidance& guidance);

  PoseDiffusionConfig config;
  PoseNet net{nullptr};
  CosineSchedule schedule;
};

struct CategoryRecogniser::Impl {
  Impl(const RecogniserConfig& config, std::uint64_t seed);
  std::vector<CategoryScore> recognise(const std::vector<float>& descriptor);

  RecogniserConfig config;
  RecogniserNet net{nullptr};
};

}  // namespace gopla::nn
