// The learned mapper's network and inputs (affordance_net.hpp), following
// paper eq. 1: PointNet++ scene features, a first Perceiver that attends to
// them with the anchor's token, a second that adds the relation and decodes
// one logit per point. Condition "instruction" (V1) swaps the anchor and the
// relation for the instruction's words, read by the latents first.
#include "affordance_net.hpp"

#include "gopla/nn/instruction_features.hpp"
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

namespace {

// The scene's indices, shared by all its examples (tensors are not copied).
void share_indices(const SceneIndices& s, AffordanceExample& e) {
  e.centres1 = s.centres1;
  e.groups1 = s.groups1;
  e.centres2 = s.centres2;
  e.groups2 = s.groups2;
  e.index2 = s.index2;
  e.weight2 = s.weight2;
  e.index1 = s.index1;
  e.weight1 = s.weight1;
}

}  // namespace

AffordanceExample affordance_example(const Eigen::Matrix3Xf& points, const SceneIndices& indices,
                                     const AnchorQuery& anchor, const Eigen::Vector3f& object_size,
                                     const std::vector<float>& category) {
  AffordanceExample e;
  const auto n = static_cast<int64_t>(points.cols());
  e.xyz = float_tensor(points.data(), {n, 3});  // column-major 3×N is row-major N×3
  const Eigen::MatrixXf f = point_features(points, anchor);
  e.features = float_tensor(f.data(), {n, kPointFeatureCount});
  share_indices(indices, e);
  const Eigen::VectorXf g = plan_geometry(anchor, object_size);
  e.plan = float_tensor(g.data(), {kPlanGeometryCount});
  e.category = float_tensor(category.data(), {static_cast<int64_t>(category.size())});
  e.relation = torch::tensor(static_cast<int64_t>(anchor.relation), torch::kInt64);
  return e;
}

int64_t point_feature_width(const AffordanceModelConfig& config) {
  return config.by_instruction() ? kScenePointFeatureCount + config.category_dim : kPointFeatureCount;
}

InstructionTokens instruction_tokens(const std::string& text, const AffordanceModelConfig& config,
                                     const CategoryFeatures& categories) {
  const int length = config.max_words, dim = config.category_dim;
  std::vector<std::int64_t> ids(static_cast<std::size_t>(length), 0);
  std::vector<float> features(static_cast<std::size_t>(length * dim), 0.0F);
  const std::vector<std::string> words = instruction_words(text, length);
  for (std::size_t i = 0; i < words.size(); ++i) {
    ids[i] = word_bucket(words[i], config.vocabulary);
    const std::vector<float> f = categories.of(words[i]);
    std::copy(f.begin(), f.end(), features.begin() + static_cast<std::ptrdiff_t>(i) * dim);
  }
  return {long_tensor(ids, {length}), float_tensor(features.data(), {length, dim})};
}

AffordanceExample instruction_example(const Eigen::Matrix3Xf& points, const SceneIndices& indices,
                                      const std::vector<AnchorQuery>& objects,
                                      const CategoryFeatures& categories, const Eigen::Vector3f& object_size,
                                      const InstructionTokens& tokens) {
  AffordanceExample e;
  const auto n = static_cast<int64_t>(points.cols());
  const int64_t dim = categories.dim();
  e.xyz = float_tensor(points.data(), {n, 3});
  const std::vector<int> owner = object_of_points(points, objects);
  const Eigen::MatrixXf geometry = scene_point_features(points, owner);
  Eigen::MatrixXf f = Eigen::MatrixXf::Zero(kScenePointFeatureCount + dim, n);
  f.topRows(kScenePointFeatureCount) = geometry;
  std::vector<std::vector<float>> object_features;
  for (const AnchorQuery& o : objects) object_features.push_back(categories.of(o.category));
  for (Eigen::Index i = 0; i < n; ++i) {
    const int k = owner[static_cast<std::size_t>(i)];
    if (k < 0) continue;
    const std::vector<float>& c = object_features[static_cast<std::size_t>(k)];
    f.col(i).tail(dim) = Eigen::Map<const Eigen::VectorXf>(c.data(), dim);
  }
  e.features = float_tensor(f.data(), {n, kScenePointFeatureCount + dim});
  share_indices(indices, e);
  e.plan = float_tensor(object_size.data(), {3});
  e.words = tokens.words;
  e.word_features = tokens.features;
  return e;
}

AffordanceBatch collate(const std::vector<const AffordanceExample*>& examples) {
  auto stack = [&](torch::Tensor AffordanceExample::*member) { return stack_member(examples, member); };
  using E = AffordanceExample;
  return {stack(&E::xyz),      stack(&E::features), stack(&E::centres1),      stack(&E::groups1),
          stack(&E::centres2), stack(&E::groups2),  stack(&E::index2),        stack(&E::weight2),
          stack(&E::index1),   stack(&E::weight1),  stack(&E::plan),          stack(&E::category),
          stack(&E::relation), stack(&E::words),    stack(&E::word_features), stack(&E::label)};
}

AffordanceNetImpl::AffordanceNetImpl(const AffordanceModelConfig& c) : by_instruction_(c.by_instruction()) {
  const int64_t w = c.width, features = point_feature_width(c);
  sa1_ = register_module("sa1", SetAbstraction(features, Widths{32, w}, c.radius1));
  sa2_ = register_module("sa2", SetAbstraction(w, Widths{w, 2 * w}, c.radius2));
  fp2_ = register_module("fp2", FeaturePropagation(2 * w + w, Widths{2 * w, w}));
  fp1_ = register_module("fp1", FeaturePropagation(w + features, Widths{w, w}));
  if (by_instruction_) {
    word_embedding_ = register_module("word_embedding", torch::nn::Embedding(c.vocabulary, c.word_dim));
    word_position_ = register_parameter("word_position", torch::randn({c.max_words, c.word_dim}) * 0.02);
    word_token_ = register_module("word_token", Mlp(Widths{c.word_dim + c.category_dim, w, w}, false));
    object_token_ = register_module("object_token", Mlp(Widths{3, w, w}, false));
    words_cross_ = register_module("words_cross", PerceiverBlock(w, c.heads));
  } else {
    anchor_position_ = register_module("anchor_position", Mlp(Widths{kPlanGeometryCount, w, w}));
    anchor_token_ = register_module("anchor_token", Mlp(Widths{w + c.category_dim, w, w}, false));
    relation_ = register_module("relation", torch::nn::Embedding(kRelationCount, c.relation_dim));
    relation_token_ = register_module("relation_token", Mlp(Widths{c.relation_dim, w}, false));
  }
  latents_ = register_parameter("latents", torch::randn({c.latents, w}) * 0.02);
  encode_cross_ = register_module("encode_cross", PerceiverBlock(w, c.heads));
  encode_self_ = register_module("encode_self", PerceiverBlock(w, c.heads));
  decode_self_ = register_module("decode_self", PerceiverBlock(w, c.heads));
  decode_cross_ = register_module("decode_cross", PerceiverBlock(w, c.heads));
  const int64_t head = by_instruction_ ? w + w : w + w + c.relation_dim;
  head_ = register_module("head", Mlp(Widths{head, w, 1}, false));
}

// First Perceiver: latents, shifted by the anchor's token, read the scene
// (its level-1 features: 8x fewer tokens than points, the same extent).
// Second: the relation joins them. The token is the anchor's and the relation's.
torch::Tensor AffordanceNetImpl::plan_latents(const AffordanceBatch& b, const torch::Tensor& level1,
                                              torch::Tensor* token) {
  const torch::Tensor anchor =
      anchor_token_->forward(torch::cat({anchor_position_->forward(b.plan), b.category}, -1));
  torch::Tensor latents = latents_.unsqueeze(0).expand({b.xyz.size(0), -1, -1}) + anchor.unsqueeze(1);
  latents = encode_self_->self_attend(encode_cross_->forward(latents, level1));
  const torch::Tensor relation = relation_->forward(b.relation);  // [B, r]
  *token = torch::cat({anchor, relation}, -1);
  return decode_self_->self_attend(latents + relation_token_->forward(relation).unsqueeze(1));
}

// V1: the latents, shifted by the instruction's mean word token and the
// object's size, read the words (in order: position embeddings), then the
// scene; nothing tells them which words name the anchor or the relation.
torch::Tensor AffordanceNetImpl::instruction_latents(const AffordanceBatch& b, const torch::Tensor& level1,
                                                     torch::Tensor* token) {
  const torch::Tensor words = word_token_->forward(
      torch::cat({word_embedding_->forward(b.words) + word_position_, b.word_features}, -1));  // [B, L, w]
  const torch::Tensor mask = (b.words > 0).to(torch::kFloat32).unsqueeze(-1);
  *token = (words * mask).sum(1) / mask.sum(1).clamp_min(1) + object_token_->forward(b.plan);
  torch::Tensor latents = latents_.unsqueeze(0).expand({b.xyz.size(0), -1, -1}) + token->unsqueeze(1);
  latents = words_cross_->forward(latents, words);
  latents = encode_self_->self_attend(encode_cross_->forward(latents, level1));
  return decode_self_->self_attend(latents);
}

torch::Tensor AffordanceNetImpl::forward(const AffordanceBatch& b, const torch::Tensor& queries) {
  torch::Tensor xyz1;
  const torch::Tensor f1 = sa1_->forward(b.xyz, b.features, b.centres1, b.groups1, &xyz1);  // [B, M1, w]
  const torch::Tensor f2 = sa2_->forward(xyz1, f1, b.centres2, b.groups2);                  // [B, M2, 2w]
  const torch::Tensor level1 = fp2_->forward(f2, b.index2, b.weight2, f1);                  // [B, M1, w]
  torch::Tensor token;
  const torch::Tensor latents =
      by_instruction_ ? instruction_latents(b, level1, &token) : plan_latents(b, level1, &token);

  // Every queried point reads the latents back.
  const bool subset = queries.defined();
  const torch::Tensor index1 = subset ? batch_gather(b.index1, queries) : b.index1;
  const torch::Tensor weight1 = subset ? batch_gather(b.weight1, queries) : b.weight1;
  const torch::Tensor skip = subset ? batch_gather(b.features, queries) : b.features;
  const torch::Tensor points = fp1_->forward(level1, index1, weight1, skip);  // [B, Q, w]
  const torch::Tensor decoded = decode_cross_->forward(points, latents);
  const int64_t n = points.size(1);
  return head_->forward(torch::cat({decoded, token.unsqueeze(1).expand({-1, n, -1})}, -1)).squeeze(-1);
}

}  // namespace gopla::nn
