// Network blocks of the learned stages (modules.hpp).
#include "modules.hpp"

#include <cmath>

namespace gopla::nn {

torch::Tensor long_tensor(const std::vector<std::int64_t>& values, std::vector<int64_t> shape) {
  return torch::from_blob(const_cast<std::int64_t*>(values.data()), shape, torch::kInt64).clone();
}

torch::Tensor float_tensor(const float* values, std::vector<int64_t> shape) {
  return torch::from_blob(const_cast<float*>(values), shape, torch::kFloat32).clone();
}

torch::Tensor batch_gather(const torch::Tensor& values, const torch::Tensor& index) {
  const int64_t b = values.size(0), n = values.size(1), c = values.size(2);
  const torch::Tensor offset = torch::arange(b, index.options()).mul(n).view({b, 1});
  const torch::Tensor flat = index.reshape({b, -1}).add(offset).reshape({-1});
  std::vector<int64_t> shape = index.sizes().vec();
  shape.push_back(c);
  return values.reshape({b * n, c}).index_select(0, flat).view(shape);
}

MlpImpl::MlpImpl(const std::vector<int64_t>& widths, bool last_activation)
    : last_activation_(last_activation) {
  for (std::size_t i = 1; i < widths.size(); ++i)
    layers_.push_back(
        register_module("linear" + std::to_string(i - 1), torch::nn::Linear(widths[i - 1], widths[i])));
}

torch::Tensor MlpImpl::forward(torch::Tensor x) {
  for (std::size_t i = 0; i < layers_.size(); ++i) {
    x = layers_[i]->forward(x);
    if (last_activation_ || i + 1 < layers_.size()) x = torch::relu(x);
  }
  return x;
}

SetAbstractionImpl::SetAbstractionImpl(int64_t in_features, const std::vector<int64_t>& widths, double radius)
    : radius_(radius) {
  std::vector<int64_t> all{in_features + 3};
  all.insert(all.end(), widths.begin(), widths.end());
  mlp_ = register_module("mlp", Mlp(all));
}

torch::Tensor SetAbstractionImpl::forward(const torch::Tensor& xyz, const torch::Tensor& features,
                                          const torch::Tensor& centres, const torch::Tensor& groups,
                                          torch::Tensor* centre_xyz) {
  const torch::Tensor centre = batch_gather(xyz, centres);                                     // [B, M, 3]
  const torch::Tensor relative = (batch_gather(xyz, groups) - centre.unsqueeze(2)) / radius_;  // [B, M, K, 3]
  torch::Tensor grouped =
      features.defined() ? torch::cat({relative, batch_gather(features, groups)}, -1) : relative;
  if (centre_xyz != nullptr) *centre_xyz = centre;
  return std::get<0>(mlp_->forward(grouped).max(2));
}

FeaturePropagationImpl::FeaturePropagationImpl(int64_t in_features, const std::vector<int64_t>& widths) {
  std::vector<int64_t> all{in_features};
  all.insert(all.end(), widths.begin(), widths.end());
  mlp_ = register_module("mlp", Mlp(all));
}

torch::Tensor FeaturePropagationImpl::forward(const torch::Tensor& known, const torch::Tensor& index,
                                              const torch::Tensor& weight, const torch::Tensor& skip) {
  const torch::Tensor interpolated = (batch_gather(known, index) * weight.unsqueeze(-1)).sum(2);  // [B, N, C]
  return mlp_->forward(skip.defined() ? torch::cat({interpolated, skip}, -1) : interpolated);
}

AttentionImpl::AttentionImpl(int64_t width, int64_t heads) : heads_(heads) {
  q_ = register_module("q", torch::nn::Linear(width, width));
  k_ = register_module("k", torch::nn::Linear(width, width));
  v_ = register_module("v", torch::nn::Linear(width, width));
  out_ = register_module("out", torch::nn::Linear(width, width));
}

torch::Tensor AttentionImpl::forward(const torch::Tensor& query, const torch::Tensor& context) {
  const int64_t b = query.size(0), lq = query.size(1), lk = context.size(1), e = query.size(2);
  const int64_t d = e / heads_;
  auto split = [&](const torch::Tensor& x, int64_t l) { return x.view({b, l, heads_, d}).transpose(1, 2); };
  const torch::Tensor q = split(q_->forward(query), lq), k = split(k_->forward(context), lk),
                      v = split(v_->forward(context), lk);
  const torch::Tensor weights =
      torch::softmax(torch::matmul(q, k.transpose(-2, -1)) / std::sqrt(double(d)), -1);
  return out_->forward(torch::matmul(weights, v).transpose(1, 2).reshape({b, lq, e}));
}

PerceiverBlockImpl::PerceiverBlockImpl(int64_t width, int64_t heads) {
  norm_x_ = register_module("norm_x", torch::nn::LayerNorm(torch::nn::LayerNormOptions({width})));
  norm_context_ = register_module("norm_context", torch::nn::LayerNorm(torch::nn::LayerNormOptions({width})));
  norm_mlp_ = register_module("norm_mlp", torch::nn::LayerNorm(torch::nn::LayerNormOptions({width})));
  attention_ = register_module("attention", Attention(width, heads));
  mlp_ = register_module("mlp", Mlp(Widths{width, 2 * width, width}, false));
}

torch::Tensor PerceiverBlockImpl::forward(torch::Tensor x, const torch::Tensor& context) {
  x = x + attention_->forward(norm_x_->forward(x), norm_context_->forward(context));
  return x + mlp_->forward(norm_mlp_->forward(x));
}

torch::Tensor step_embedding(const torch::Tensor& t, int64_t width) {
  const int64_t half = width / 2;
  const torch::Tensor freq =
      torch::exp(torch::arange(half, t.options()).mul(-std::log(1000.0) / static_cast<double>(half)));
  const torch::Tensor angle = t.unsqueeze(-1) * 1000.0 * freq;
  return torch::cat({torch::sin(angle), torch::cos(angle)}, -1);
}

}  // namespace gopla::nn
