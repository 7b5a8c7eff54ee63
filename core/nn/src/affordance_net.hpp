// The network of the learned mapper (affordance_model.hpp) and its inputs.
#pragma once

#include <torch/torch.h>

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "gopla/nn/affordance_model.hpp"
#include "modules.hpp"

namespace gopla::nn {

// One plan on one scene, as tensors without the batch dimension. The index
// tensors depend on the scene only and are shared between its plans.
struct AffordanceExample {
  torch::Tensor xyz, features;  // [N, 3], [N, 5]
  torch::Tensor centres1, groups1, centres2,
      groups2;                                     // [M1], [M1, K], [M2], [M2, K] (level 2 indexes level 1)
  torch::Tensor index2, weight2, index1, weight1;  // [M1, 3] into level 2, [N, 3] into level 1
  torch::Tensor plan, category;                    // [11], [C]
  torch::Tensor relation;                          // [] int64
  torch::Tensor label;                             // [N] (training only)
};

// The scene's sampling and neighbour indices (plain C++ work, once per scene).
struct SceneIndices {
  torch::Tensor centres1, groups1, centres2, groups2, index2, weight2, index1, weight1;
};
[[nodiscard]] SceneIndices scene_indices(const Eigen::Matrix3Xf& points, const AffordanceModelConfig& config,
                                         std::uint64_t seed = 0);

[[nodiscard]] AffordanceExample affordance_example(const Eigen::Matrix3Xf& points,
                                                   const SceneIndices& indices, const AnchorQuery& anchor,
                                                   const Eigen::Vector3f& object_size,
                                                   const std::vector<float>& category);

// The examples stacked along a new batch dimension.
struct AffordanceBatch {
  torch::Tensor xyz, features, centres1, groups1, centres2, groups2, index2, weight2, index1, weight1, plan,
      category, relation, label;
};
[[nodiscard]] AffordanceBatch collate(const std::vector<const AffordanceExample*>& examples);

class AffordanceNetImpl : public torch::nn::Module {
 public:
  explicit AffordanceNetImpl(const AffordanceModelConfig& config);
  // Affordance logits [B, Q] of the points `queries` [B, Q] (int64), or of
  // every point [B, N] when `queries` is undefined. The scene is encoded from
  // all points either way; training decodes a random subset (4x cheaper).
  torch::Tensor forward(const AffordanceBatch& batch, const torch::Tensor& queries = {});

 private:
  SetAbstraction sa1_{nullptr}, sa2_{nullptr};
  FeaturePropagation fp2_{nullptr}, fp1_{nullptr};
  Mlp anchor_position_{nullptr}, anchor_token_{nullptr}, relation_token_{nullptr}, head_{nullptr};
  torch::nn::Embedding relation_{nullptr};
  torch::Tensor latents_;
  PerceiverBlock encode_cross_{nullptr}, encode_self_{nullptr}, decode_self_{nullptr}, decode_cross_{nullptr};
};
TORCH_MODULE(AffordanceNet);

}  // namespace gopla::nn
