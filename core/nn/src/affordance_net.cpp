// The learned mapper's network and inputs (affordance_net.hpp), following
// paper eq. 1: PointNet++ scene features, a first Perceiver that attends to
// them with the anchor's token, a second that adds the relation and decodes
// one logit per point.
#include "affordance_net.hpp"

#include "neighbours.hpp"

namespace gopla::nn {

SceneIndices scene_indices(const Eigen::Matrix3Xf& points, const AffordanceModelConfig& config,
                           std::uint64_t seed) {
  const int m1 = config.centers1, m2 = config.centers2, k = config.neighbours;
  const auto n = static_cast<int64_t>(points.cols());
  SceneIndices s;
  const std::vector<std::int64_t> c1 = sample_farthest(points, m1, seed);
  const Eigen::Matrix3Xf level1 = gather(points, c1);
  const std::vector<std::int64_t> c2 = sample_farthest(level1, m2, seed);
  const Eigen::Matrix3Xf level2 = gather(level1, c2);
  s.centres1 = long_tensor(c1, {m1});
  s.groups1 = long_tensor(ball_query(points, level1, config.radius1, k), {m1, k});
  s.centres2 = long_tensor(c2, {m2});
  s.groups2 = long_tensor(ball_query(level1, level2, config.radius2, k), {m2, k});
  const Interpolation up2 = interpolation(level2, level1), up1 = interpolation(level1, points);
  s.index2 = long_tensor(up2.index, {m1, 3});
  s.weight2 = float_tensor(up2.weight.data(), {m1, 3});
  s.index1 = long_tensor(up1.index, {n, 3});
  s.weight1 = float_tensor(up1.weight.data(), {n, 3});
  return s;
}

AffordanceExample affordance_example(const Eigen::Matrix3Xf& points, const SceneIndices& indices,
                                     const AnchorQuery& anchor, const Eigen::Vector3f& object_size,
                                     const std::vector<float>& category) {
  AffordanceExample e;
  const auto n = static_cast<int64_t>(points.cols());
  e.xyz = float_tensor(points.data(), {n, 3});  // column-major 3×N is row-major N×3
  const Eigen::MatrixXf f = point_features(points, anchor);
  e.features = float_tensor(f.data(), {n, kPointFeatureCount});
  e.centres1 = indices.centres1;
  e.groups1 = indices.groups1;
  e.centres2 = indices.centres2;
  e.groups2 = indices.groups2;
  e.index2 = indices.index2;
  e.weight2 = indices.weight2;
  e.index1 = indices.index1;
  e.weight1 = indices.weight1;
  const Eigen::VectorXf g = plan_geometry(anchor, object_size);
  e.plan = float_tensor(g.data(), {kPlanGeometryCount});
  e.category = float_tensor(category.data(), {static_cast<int64_t>(category.size())});
  e.relation = torch::tensor(static_cast<int64_t>(anchor.relation), torch::kInt64);
  return e;
}

AffordanceBatch collate(const std::vector<const AffordanceExample*>& examples) {
  auto stack = [&](torch::Tensor AffordanceExample::*member) { return stack_member(examples, member); };
  using E = AffordanceExample;
  return {stack(&E::xyz),      stack(&E::features), stack(&E::centres1), stack(&E::groups1),
          stack(&E::centres2), stack(&E::groups2),  stack(&E::index2),   stack(&E::weight2),
          stack(&E::index1),   stack(&E::weight1),  stack(&E::plan),     stack(&E::category),
          stack(&E::relation), stack(&E::label)};
}

AffordanceNetImpl::AffordanceNetImpl(const AffordanceModelConfig& c) {
  const int64_t w = c.width;
  sa1_ = register_module("sa1", SetAbstraction(kPointFeatureCount, Widths{32, w}, c.radius1));
  sa2_ = register_module("sa2", SetAbstraction(w, Widths{w, 2 * w}, c.radius2));
  fp2_ = register_module("fp2", FeaturePropagation(2 * w + w, Widths{2 * w, w}));
  fp1_ = register_module("fp1", FeaturePropagation(w + kPointFeatureCount, Widths{w, w}));
  anchor_position_ = register_module("anchor_position", Mlp(Widths{kPlanGeometryCount, w, w}));
  anchor_token_ = register_module("anchor_token", Mlp(Widths{w + c.category_dim, w, w}, false));
  relation_ = register_module("relation", torch::nn::Embedding(kRelationCount, c.relation_dim));
  relation_token_ = register_module("relation_token", Mlp(Widths{c.relation_dim, w}, false));
  latents_ = register_parameter("latents", torch::randn({c.latents, w}) * 0.02);
  encode_cross_ = register_module("encode_cross", PerceiverBlock(w, c.heads));
  encode_self_ = register_module("encode_self", PerceiverBlock(w, c.heads));
  decode_self_ = register_module("decode_self", PerceiverBlock(w, c.heads));
  decode_cross_ = register_module("decode_cross", PerceiverBlock(w, c.heads));
  head_ = register_module("head", Mlp(Widths{w + w + c.relation_dim, w, 1}, false));
}

torch::Tensor AffordanceNetImpl::forward(const AffordanceBatch& b, const torch::Tensor& queries) {
  torch::Tensor xyz1;
  const torch::Tensor f1 = sa1_->forward(b.xyz, b.features, b.centres1, b.groups1, &xyz1);  // [B, M1, w]
  const torch::Tensor f2 = sa2_->forward(xyz1, f1, b.centres2, b.groups2);                  // [B, M2, 2w]
  const torch::Tensor level1 = fp2_->forward(f2, b.index2, b.weight2, f1);                  // [B, M1, w]

  // First Perceiver: latents, shifted by the anchor's token, read the scene
  // (its level-1 features: 8x fewer tokens than points, the same extent).
  const torch::Tensor anchor =
      anchor_token_->forward(torch::cat({anchor_position_->forward(b.plan), b.category}, -1));
  torch::Tensor latents = latents_.unsqueeze(0).expand({b.xyz.size(0), -1, -1}) + anchor.unsqueeze(1);
  latents = encode_self_->self_attend(encode_cross_->forward(latents, level1));

  // Second Perceiver: the relation joins, and every queried point reads the latents back.
  const torch::Tensor relation = relation_->forward(b.relation);  // [B, r]
  latents = decode_self_->self_attend(latents + relation_token_->forward(relation).unsqueeze(1));
  const bool subset = queries.defined();
  const torch::Tensor index1 = subset ? batch_gather(b.index1, queries) : b.index1;
  const torch::Tensor weight1 = subset ? batch_gather(b.weight1, queries) : b.weight1;
  const torch::Tensor skip = subset ? batch_gather(b.features, queries) : b.features;
  const torch::Tensor points = fp1_->forward(level1, index1, weight1, skip);  // [B, Q, w]
  const torch::Tensor decoded = decode_cross_->forward(points, latents);
  const int64_t n = points.size(1);
  const torch::Tensor joined = torch::cat(
      {decoded, anchor.unsqueeze(1).expand({-1, n, -1}), relation.unsqueeze(1).expand({-1, n, -1})}, -1);
  return head_->forward(joined).squeeze(-1);
}

}  // namespace gopla::nn
