// The learned planner's network and inputs (pose_net.hpp): a PointNet++
// object encoder, a local-geometry encoder of k_a points drawn from the coarse
// map, and a residual MLP denoiser that predicts the clean pose (paper §III-D).
#include "pose_net.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "diffusion.hpp"
#include "gopla/nn/features.hpp"
#include "neighbours.hpp"

namespace gopla::nn {

namespace {

// `count` indices drawn without replacement with probability ∝ weight²
// (exponential keys: the smallest -log(u)/w win), topped up cyclically when
// fewer weights are positive. Uniform when none is.
std::vector<std::int64_t> weighted_draw(const Eigen::VectorXf& weight, int count, std::uint64_t seed) {
  GaussianSource random(seed);
  std::vector<std::pair<double, std::int64_t>> keys;
  for (Eigen::Index i = 0; i < weight.size(); ++i) {
    const double w = weight(i) > 0 ? double(weight(i)) * weight(i) : 0.0;
    const double u = random.uniform();
    if (w > 0) keys.emplace_back(-std::log(u) / w, i);
  }
  if (keys.empty()) {
    random = GaussianSource(seed);
    for (Eigen::Index i = 0; i < weight.size(); ++i) keys.emplace_back(random.uniform(), i);
  }
  const auto kept = std::min<std::size_t>(keys.size(), static_cast<std::size_t>(count));
  std::partial_sort(keys.begin(), keys.begin() + static_cast<std::ptrdiff_t>(kept), keys.end());
  std::vector<std::int64_t> out(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i)
    out[static_cast<std::size_t>(i)] = keys[static_cast<std::size_t>(i) % kept].second;
  return out;
}

}  // namespace

PoseExample pose_example(const Eigen::Matrix3Xf& scene_points, const Eigen::VectorXf& fine,
                         const Eigen::VectorXf& coarse, const Eigen::Matrix3Xf& object_points,
                         const PoseDiffusionConfig& c, std::uint64_t seed) {
  PoseExample e;
  const Eigen::Matrix3Xf object =
      gather(object_points, sample_farthest(object_points, c.object_points, seed));
  const std::vector<std::int64_t> centres = sample_farthest(object, c.object_centers, seed);
  e.object_xyz = float_tensor(object.data(), {c.object_points, 3});
  e.object_centres = long_tensor(centres, {c.object_centers});
  e.object_groups = long_tensor(nearest(object, gather(object, centres), c.object_neighbours),
                                {c.object_centers, c.object_neighbours});
  const Eigen::Vector3f size = object.rowwise().maxCoeff() - object.rowwise().minCoeff();
  e.object_size = float_tensor(size.data(), {3});

  const auto n = static_cast<int64_t>(scene_points.cols());
  e.scene_xyz = float_tensor(scene_points.data(), {n, 3});
  e.fine = float_tensor(fine.data(), {n});
  e.coarse = float_tensor(coarse.data(), {n});
  const std::vector<std::int64_t> drawn = weighted_draw(coarse, c.affordance_points, seed);
  e.affordance_index = long_tensor(drawn, {c.affordance_points});
  e.affordance_groups = long_tensor(nearest(scene_points, gather(scene_points, drawn), c.scene_neighbours),
                                    {c.affordance_points, c.scene_neighbours});
  const SceneFrame frame = scene_frame(scene_points);
  e.frame = torch::tensor({frame.center.x(), frame.center.y(), frame.scale}, torch::kFloat32);
  return e;
}

PoseBatchTensors collate(const std::vector<const PoseExample*>& examples) {
  auto stack = [&](torch::Tensor PoseExample::*member) { return stack_member(examples, member); };
  using E = PoseExample;
  return {stack(&E::object_xyz),
          stack(&E::object_centres),
          stack(&E::object_groups),
          stack(&E::object_size),
          stack(&E::scene_xyz),
          stack(&E::fine),
          stack(&E::coarse),
          stack(&E::affordance_index),
          stack(&E::affordance_groups),
          stack(&E::frame),
          stack(&E::target)};
}

torch::Tensor normalise_pose(double x, double y, double yaw, const Eigen::Vector3f& frame) {
  return torch::tensor(
      {static_cast<float>((x - frame.x()) / frame.z()), static_cast<float>((y - frame.y()) / frame.z()),
       static_cast<float>(std::cos(yaw)), static_cast<float>(std::sin(yaw))},
      torch::kFloat32);
}

PoseNetImpl::PoseNetImpl(const PoseDiffusionConfig& c) : width_(c.width) {
  const int64_t w = c.width;
  object_local_ = register_module("object_local", Mlp(Widths{6, 64, 128}));
  object_global_ = register_module("object_global", Mlp(Widths{128, 128}));
  affordance_local_ = register_module("affordance_local", Mlp(Widths{5, 64, 64}));
  affordance_point_ = register_module("affordance_point", Mlp(Widths{64 + 4, 128}));
  condition_ = register_module("condition", Mlp(Widths{128 + 3 + 256, w, w}));
  step_ = register_module("step", Mlp(Widths{64, w}));
  input_ = register_module("input", torch::nn::Linear(5, w));
  for (int i = 0; i < c.blocks; ++i) {
    blocks_.push_back(register_module("block" + std::to_string(i), Mlp(Widths{w, w, w}, false)));
    block_conditions_.push_back(
        register_module("block_condition" + std::to_string(i), torch::nn::Linear(w, w)));
    block_norms_.push_back(register_module("block_norm" + std::to_string(i),
                                           torch::nn::LayerNorm(torch::nn::LayerNormOptions({w}))));
  }
  output_norm_ = register_module("output_norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({w})));
  output_ = register_module("output", torch::nn::Linear(w, 4));
}

torch::Tensor PoseNetImpl::condition(const PoseBatchTensors& b) {
  // Object: local groups around 32 centres (PointNet++ level), then global max.
  const torch::Tensor centre = batch_gather(b.object_xyz, b.object_centres);  // [B, Mo, 3]
  const torch::Tensor grouped = batch_gather(b.object_xyz, b.object_groups);  // [B, Mo, K, 3]
  const torch::Tensor local = torch::cat({(grouped - centre.unsqueeze(2)) / 0.05, grouped / 0.2}, -1);
  const torch::Tensor object_parts = std::get<0>(object_local_->forward(local).max(2));  // [B, Mo, 128]
  const torch::Tensor z_object =
      torch::cat({std::get<0>(object_global_->forward(object_parts).max(1)), b.object_size / 0.2}, -1);

  // Affordance: the geometry around each drawn point, with its position and values.
  const torch::Tensor point = batch_gather(b.scene_xyz, b.affordance_index);    // [B, ka, 3]
  const torch::Tensor around = batch_gather(b.scene_xyz, b.affordance_groups);  // [B, ka, Ks, 3]
  const torch::Tensor around_fine =
      batch_gather(b.fine.unsqueeze(-1), b.affordance_groups);  // [B, ka, Ks, 1]
  const torch::Tensor neighbourhood =
      torch::cat({(around - point.unsqueeze(2)) / 0.1, around.narrow(-1, 2, 1) / 0.1, around_fine}, -1);
  const torch::Tensor shape = std::get<0>(affordance_local_->forward(neighbourhood).max(2));  // [B, ka, 64]
  const torch::Tensor centre_xy = b.frame.narrow(-1, 0, 2).unsqueeze(1),
                      scale = b.frame.narrow(-1, 2, 1).unsqueeze(1);
  const torch::Tensor where = (point.narrow(-1, 0, 2) - centre_xy) / scale;
  const torch::Tensor values =
      torch::stack({batch_gather(b.coarse.unsqueeze(-1), b.affordance_index).squeeze(-1),
                    batch_gather(b.fine.unsqueeze(-1), b.affordance_index).squeeze(-1)},
                   -1);
  const torch::Tensor per_point =
      affordance_point_->forward(torch::cat({shape, where, values}, -1));  // [B, ka, 128]
  const torch::Tensor z_affordance = torch::cat({per_point.mean(1), std::get<0>(per_point.max(1))}, -1);
  return condition_->forward(torch::cat({z_object, z_affordance}, -1));
}

torch::Tensor PoseNetImpl::spatial(const torch::Tensor& x, const PoseBatchTensors& b) {
  const torch::Tensor centre_xy = b.frame.narrow(-1, 0, 2).unsqueeze(1),
                      scale = b.frame.narrow(-1, 2, 1).unsqueeze(1);
  const torch::Tensor xy = x.narrow(-1, 0, 2) * scale + centre_xy;           // [B, H, 2] metres
  const torch::Tensor scene_xy = b.scene_xyz.narrow(-1, 0, 2).unsqueeze(1);  // [B, 1, N, 2]
  const torch::Tensor distance = (xy.unsqueeze(2) - scene_xy).square().sum(-1).add(1e-8).sqrt();  // [B, H, N]
  const int64_t k = std::min<int64_t>(16, distance.size(-1));
  const auto [near, index] = distance.topk(k, -1, /*largest=*/false);
  const torch::Tensor weight = 1.0 / (near + 0.01);
  const torch::Tensor value = b.fine.unsqueeze(1).expand({-1, x.size(1), -1}).gather(-1, index);
  return ((weight * value).sum(-1) / weight.sum(-1)).unsqueeze(-1);
}

torch::Tensor PoseNetImpl::denoise(const torch::Tensor& x, const torch::Tensor& spatial,
                                   const torch::Tensor& t, const torch::Tensor& condition) {
  const torch::Tensor c = condition.unsqueeze(1);
  torch::Tensor h = input_->forward(torch::cat({x, spatial}, -1)) + step_->forward(step_embedding(t, 64)) + c;
  for (std::size_t i = 0; i < blocks_.size(); ++i)
    h = h + blocks_[i]->forward(torch::silu(block_norms_[i]->forward(h)) + block_conditions_[i]->forward(c));
  return output_->forward(output_norm_->forward(h));
}

}  // namespace gopla::nn
