// What the training loop (training.cpp) needs from one model: its examples
// and the loss of a batch. Each model's trainer is in <model>_trainer.cpp;
// make_trainer picks the one of a ModelKind. Included only by core/nn's own
// sources.
#pragma once

#include <torch/torch.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gopla/nn/training.hpp"
#include "training_data.hpp"

namespace gopla::nn {

class Trainer {
 public:
  virtual ~Trainer() = default;
  virtual std::size_t size(bool validation) const = 0;
  virtual torch::Tensor loss(const std::vector<std::size_t>& batch, bool validation, std::uint64_t seed) = 0;
  virtual torch::nn::Module& module() = 0;
  virtual nlohmann::json config() const = 0;
  virtual std::string name() const = 0;
  // A line on the epoch's validation, once it is done ("" for none).
  virtual std::string validation_note() { return {}; }
};

// What a trainer is made from: the run's options, the model's config (the
// resume file's when resuming), the data set and its split.
struct TrainerInputs {
  const TrainOptions& options;
  const nlohmann::json& config;
  const TrainingData& data;
  const std::vector<bool>& is_val;                      // per sample of `data`: held out for validation
  int readers;                                          // threads that read the recogniser's object views
  const std::function<void(const std::string&)>& note;  // e.g. how many examples were skipped
};

// The trainer of `model`, its model made from `inputs.options.seed` and its
// examples added, in the order of the samples.
[[nodiscard]] std::unique_ptr<Trainer> make_trainer(ModelKind model, const TrainerInputs& inputs);

[[nodiscard]] std::unique_ptr<Trainer> make_mapper_trainer(const TrainerInputs& inputs);
[[nodiscard]] std::unique_ptr<Trainer> make_planner_trainer(const TrainerInputs& inputs);
[[nodiscard]] std::unique_ptr<Trainer> make_recogniser_trainer(const TrainerInputs& inputs);

}  // namespace gopla::nn
