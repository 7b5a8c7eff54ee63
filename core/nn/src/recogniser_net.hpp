// The recogniser's network (recogniser.hpp): the standardised descriptor
// through `layers` hidden layers (Linear, ReLU, dropout) to one logit per
// category. Included only by core/nn's own sources and tests.
#pragma once

#include <torch/torch.h>

#include "gopla/nn/recogniser.hpp"

namespace gopla::nn {

class RecogniserNetImpl : public torch::nn::Module {
 public:
  explicit RecogniserNetImpl(const RecogniserConfig& config);
  // [B, inputs] raw descriptors -> [B, categories] logits.
  torch::Tensor forward(const torch::Tensor& descriptors);
  // Sets the standardisation (the config's, when measured).
  void set_standardisation(const std::vector<float>& mean, const std::vector<float>& std);

 private:
  torch::nn::Sequential body_{nullptr};
  torch::Tensor mean_, inverse_std_;
  std::vector<int> ignored_;  // RecogniserConfig::ignored_inputs
  double input_dropout_ = 0;  // RecogniserConfig::input_dropout
};
TORCH_MODULE(RecogniserNet);

}  // namespace gopla::nn
