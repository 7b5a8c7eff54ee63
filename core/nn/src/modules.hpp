// The network blocks of the learned stages (libtorch): shared MLPs, PointNet++
// set abstraction and feature propagation over precomputed indices
// (neighbours.hpp), and Perceiver attention blocks. Included only by core/nn's
// own sources and tests.
#pragma once

#include <torch/torch.h>

#include <vector>

namespace gopla::nn {

// Layer widths (a named type: torch module holders cannot forward a braced list).
using Widths = std::vector<int64_t>;

// Copies of plain arrays as tensors of `shape` (row-major).
[[nodiscard]] torch::Tensor long_tensor(const std::vector<std::int64_t>& values, std::vector<int64_t> shape);
[[nodiscard]] torch::Tensor float_tensor(const float* values, std::vector<int64_t> shape);

// One member of every example stacked along a new batch dimension (undefined
// when the first example's is: the labels at inference).
template <typename Example>
[[nodiscard]] torch::Tensor stack_member(const std::vector<const Example*>& examples,
                                         torch::Tensor Example::*member) {
  std::vector<torch::Tensor> parts;
  parts.reserve(examples.size());
  for (const Example* e : examples) parts.push_back(e->*member);
  return parts.front().defined() ? torch::stack(parts) : torch::Tensor();
}

// Rows of `values` [B, N, C] picked by `index` [B, ...] (int64, each in [0, N)): [B, ..., C].
[[nodiscard]] torch::Tensor batch_gather(const torch::Tensor& values, const torch::Tensor& index);

// Linear layers over the last dimension with ReLU between them (and after the
// last unless `last_activation` is false).
class MlpImpl : public torch::nn::Module {
 public:
  MlpImpl(const std::vector<int64_t>& widths, bool last_activation = true);
  torch::Tensor forward(torch::Tensor x);

 private:
  std::vector<torch::nn::Linear> layers_;
  bool last_activation_;
};
TORCH_MODULE(Mlp);

// PointNet++ set abstraction: each centre's group (relative positions divided
// by the radius, plus the points' features) through a shared MLP, max-pooled.
class SetAbstractionImpl : public torch::nn::Module {
 public:
  SetAbstractionImpl(int64_t in_features, const std::vector<int64_t>& widths, double radius);
  // xyz [B, N, 3], features [B, N, C] (or undefined), centres [B, M], groups
  // [B, M, K] -> features [B, M, widths.back()]; `centre_xyz` gets [B, M, 3].
  torch::Tensor forward(const torch::Tensor& xyz, const torch::Tensor& features, const torch::Tensor& centres,
                        const torch::Tensor& groups, torch::Tensor* centre_xyz = nullptr);

 private:
  Mlp mlp_{nullptr};
  double radius_;
};
TORCH_MODULE(SetAbstraction);

// PointNet++ feature propagation: features of the known points interpolated
// to the query points (3 nearest, inverse distance), joined with the queries'
// own features and passed through a shared MLP.
class FeaturePropagationImpl : public torch::nn::Module {
 public:
  FeaturePropagationImpl(int64_t in_features, const std::vector<int64_t>& widths);
  // known [B, M, C], index/weight [B, N, 3], skip [B, N, S] -> [B, N, widths.back()].
  torch::Tensor forward(const torch::Tensor& known, const torch::Tensor& index, const torch::Tensor& weight,
                        const torch::Tensor& skip);

 private:
  Mlp mlp_{nullptr};
};
TORCH_MODULE(FeaturePropagation);

// Multi-head attention of queries [B, Lq, E] over a context [B, Lk, E].
class AttentionImpl : public torch::nn::Module {
 public:
  AttentionImpl(int64_t width, int64_t heads);
  torch::Tensor forward(const torch::Tensor& query, const torch::Tensor& context);

 private:
  torch::nn::Linear q_{nullptr}, k_{nullptr}, v_{nullptr}, out_{nullptr};
  int64_t heads_;
};
TORCH_MODULE(Attention);

// A Perceiver block: x += attention(norm(x), norm(context)); x += mlp(norm(x)).
// With context == x it is a self-attention (transformer encoder) block.
class PerceiverBlockImpl : public torch::nn::Module {
 public:
  PerceiverBlockImpl(int64_t width, int64_t heads);
  torch::Tensor forward(torch::Tensor x, const torch::Tensor& context);
  torch::Tensor self_attend(const torch::Tensor& x) { return forward(x, x); }

 private:
  torch::nn::LayerNorm norm_x_{nullptr}, norm_context_{nullptr}, norm_mlp_{nullptr};
  Attention attention_{nullptr};
  Mlp mlp_{nullptr};
};
TORCH_MODULE(PerceiverBlock);

// Sinusoidal embedding of a diffusion step t in [0, 1]: [B] -> [B, width].
[[nodiscard]] torch::Tensor step_embedding(const torch::Tensor& t, int64_t width);

}  // namespace gopla::nn
