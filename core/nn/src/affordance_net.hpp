// The network of the learned mapper (affordance_model.hpp) and its inputs.
#pragma once

#include <torch/torch.h>

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "gopla/nn/affordance_model.hpp"
#include "gopla/nn/category_features.hpp"
#include "modules.hpp"

namespace gopla::nn {

// One plan (or instruction) on one scene, as tensors without the batch
// dimension. The index tensors depend on the scene only and are shared
// between its plans.
struct AffordanceExample {
  torch::Tensor xyz, features;  // [N, 3], [N, F] (F: point_feature_width)
  torch::Tensor centres1, groups1, centres2,
      groups2;                                     // [M1], [M1, K], [M2], [M2, K] (level 2 indexes level 1)
  torch::Tensor index2, weight2, index1, weight1;  // [M1, 3] into level 2, [N, 3] into level 1
  torch::Tensor plan, category;        // [11], [C]; condition "instruction": [3] object size, undefined
  torch::Tensor relation;              // [] int64 (condition "plan")
  torch::Tensor words, word_features;  // [L] int64, [L, C] (condition "instruction")
  torch::Tensor label;                 // [N] (training only)
};

// Width of the per-point input: the plan's 5 anchor-relative features, or the
// instruction's 4 scene features and the category features of the point's object.
[[nodiscard]] int64_t point_feature_width(const AffordanceModelConfig& config);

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

// An instruction's words as the network reads them: bucket ids padded with 0
// to config.max_words, and each word's category features (zeros for padding).
struct InstructionTokens {
  torch::Tensor words, features;  // [L] int64, [L, C]
};
[[nodiscard]] InstructionTokens instruction_tokens(const std::string& text,
                                                   const AffordanceModelConfig& config,
                                                   const CategoryFeatures& categories);

// An instruction on one scene (condition "instruction"): `objects` are the
// scene's objects (box and category), `tokens` the instruction's.
[[nodiscard]] AffordanceExample instruction_example(
    const Eigen::Matrix3Xf& points, const SceneIndices& indices, const std::vector<AnchorQuery>& objects,
    const CategoryFeatures& categories, const Eigen::Vector3f& object_size, const InstructionTokens& tokens);

// The examples stacked along a new batch dimension.
struct AffordanceBatch {
  torch::Tensor xyz, features, centres1, groups1, centres2, groups2, index2, weight2, index1, weight1, plan,
      category, relation, words, word_features, label;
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
  // The condition's latents and its token [B, w] joined to every point's head
  // input: the anchor and relation of a plan, or the instruction's words.
  torch::Tensor plan_latents(const AffordanceBatch& b, const torch::Tensor& level1, torch::Tensor* token);
  torch::Tensor instruction_latents(const AffordanceBatch& b, const torch::Tensor& level1,
                                    torch::Tensor* token);

  bool by_instruction_ = false;
  SetAbstraction sa1_{nullptr}, sa2_{nullptr};
  FeaturePropagation fp2_{nullptr}, fp1_{nullptr};
  Mlp anchor_position_{nullptr}, anchor_token_{nullptr}, relation_token_{nullptr}, head_{nullptr};
  torch::nn::Embedding relation_{nullptr};
  torch::nn::Embedding word_embedding_{nullptr};  // condition "instruction"
  torch::Tensor word_position_;                   // [L, word_dim]
  Mlp word_token_{nullptr}, object_token_{nullptr};
  PerceiverBlock words_cross_{nullptr};
  torch::Tensor latents_;
  PerceiverBlock encode_cross_{nullptr}, encode_self_{nullptr}, decode_self_{nullptr}, decode_cross_{nullptr};
};
TORCH_MODULE(AffordanceNet);

}  // namespace gopla::nn
