// The network of the learned planner (pose_diffusion.hpp) and its inputs.
#pragma once

#include <torch/torch.h>

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "gopla/nn/pose_diffusion.hpp"
#include "modules.hpp"

namespace gopla::nn {

// One scene and object, as tensors without the batch dimension.
struct PoseExample {
  torch::Tensor object_xyz, object_centres, object_groups, object_size;  // [P, 3], [Mo], [Mo, K], [3]
  torch::Tensor scene_xyz, fine, coarse;                                 // [N, 3], [N], [N]
  torch::Tensor affordance_index, affordance_groups;                     // [ka], [ka, Ks] into the scene
  torch::Tensor frame;                                                   // [3]: centre x, y and half side
  torch::Tensor target;  // [4] normalised pose (training only)
};

[[nodiscard]] PoseExample pose_example(const Eigen::Matrix3Xf& scene_points, const Eigen::VectorXf& fine,
                                       const Eigen::VectorXf& coarse, const Eigen::Matrix3Xf& object_points,
                                       const PoseDiffusionConfig& config, std::uint64_t seed);

struct PoseBatchTensors {
  torch::Tensor object_xyz, object_centres, object_groups, object_size, scene_xyz, fine, coarse,
      affordance_index, affordance_groups, frame, target;
};
[[nodiscard]] PoseBatchTensors collate(const std::vector<const PoseExample*>& examples);

// Pose (x, y, yaw) <-> the network's normalised 4-vector (x, y in the scene
// frame's square, cos yaw, sin yaw).
[[nodiscard]] torch::Tensor normalise_pose(double x, double y, double yaw, const Eigen::Vector3f& frame);

class PoseNetImpl : public torch::nn::Module {
 public:
  explicit PoseNetImpl(const PoseDiffusionConfig& config);

  // z_c = [z_obj, z_aff] through an MLP: [B, width].
  torch::Tensor condition(const PoseBatchTensors& batch);
  // The paper's a^k: inverse-distance-weighted fine affordance of the 16
  // scene points nearest (in x-y) to each pose. x [B, H, 4] -> [B, H, 1].
  torch::Tensor spatial(const torch::Tensor& x, const PoseBatchTensors& batch);
  // The clean pose predicted from x [B, H, 4] at steps t [B, H] (t / K in [0, 1]).
  torch::Tensor denoise(const torch::Tensor& x, const torch::Tensor& spatial, const torch::Tensor& t,
                        const torch::Tensor& condition);

 private:
  int64_t width_;
  Mlp object_local_{nullptr}, object_global_{nullptr}, affordance_local_{nullptr}, affordance_point_{nullptr},
      condition_{nullptr}, step_{nullptr};
  torch::nn::Linear input_{nullptr}, output_{nullptr};
  std::vector<Mlp> blocks_;
  std::vector<torch::nn::Linear> block_conditions_;
  std::vector<torch::nn::LayerNorm> block_norms_;
  torch::nn::LayerNorm output_norm_{nullptr};
};
TORCH_MODULE(PoseNet);

}  // namespace gopla::nn
