// core/nn blocks: the schedule, neighbour indices, category features, point
// features (plans and instructions) and the shapes of the network blocks.
#include <gtest/gtest.h>

#include <cmath>

#include "diffusion.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/nn/category_features.hpp"
#include "gopla/nn/features.hpp"
#include "gopla/nn/instruction_features.hpp"
#include "modules.hpp"
#include "neighbours.hpp"

namespace gopla::nn {
namespace {

Eigen::Matrix3Xf grid_points(int side, float spacing) {
  Eigen::Matrix3Xf p(3, side * side);
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j)
      p.col(i * side + j) << spacing * static_cast<float>(i), spacing * static_cast<float>(j), 0;
  return p;
}

TEST(Schedule, CosineAlphaBarFallsFromOneAndStridesEndAtOne) {
  const CosineSchedule s(100);
  EXPECT_DOUBLE_EQ(s.alpha_bar(0), 1.0);
  for (int t = 1; t <= 100; ++t) EXPECT_LT(s.alpha_bar(t), s.alpha_bar(t - 1));
  EXPECT_GT(s.alpha_bar(100), 0.0);
  EXPECT_LT(s.alpha_bar(100), 1e-3);
  EXPECT_NEAR(s.alpha_bar(50), 0.5, 0.05);  // the cosine schedule's midpoint
  const std::vector<int> ten = s.strided(10);
  ASSERT_EQ(ten.size(), 10U);
  EXPECT_EQ(ten.front(), 100);
  EXPECT_EQ(ten.back(), 1);
  EXPECT_TRUE(std::is_sorted(ten.rbegin(), ten.rend()));
  EXPECT_EQ(s.strided(1), std::vector<int>{100});
  EXPECT_EQ(s.strided(1000).size(), 100U);
}

TEST(Schedule, GaussianSourceIsStandardAndRepeatable) {
  GaussianSource a(7), b(7);
  double sum = 0, sq = 0;
  for (int i = 0; i < 20000; ++i) {
    const double x = a.next();
    EXPECT_EQ(x, b.next());
    sum += x;
    sq += x * x;
  }
  EXPECT_NEAR(sum / 20000, 0.0, 0.03);
  EXPECT_NEAR(sq / 20000, 1.0, 0.04);
}

TEST(Neighbours, BallQueryKeepsPointsInsideAndPadsWithTheFirst) {
  const Eigen::Matrix3Xf points = grid_points(10, 0.01F);
  Eigen::Matrix3Xf q(3, 2);
  q << 0.0F, 5.0F, 0.0F, 5.0F, 0.0F, 0.0F;
  const std::vector<std::int64_t> idx = ball_query(points, q, 0.0101F, 8);
  // Around the corner (0, 0): itself, (0.01, 0) and (0, 0.01); padded with the first.
  EXPECT_EQ(idx[0], 0);
  for (int j = 0; j < 8; ++j)
    EXPECT_LE((points.col(idx[static_cast<std::size_t>(j)]) - q.col(0)).norm(), 0.0102F);
  EXPECT_EQ(idx[7], idx[0]);
  // Far away: the nearest point only (99, the far corner).
  EXPECT_EQ(idx[8], 99);
  EXPECT_EQ(idx[15], 99);
}

TEST(Neighbours, NearestAndInterpolationWeights) {
  const Eigen::Matrix3Xf points = grid_points(5, 0.1F);
  const Eigen::Matrix3Xf q = Eigen::Vector3f(0.1F, 0.1F, 0.0F);
  EXPECT_EQ(nearest(points, q, 1)[0], 6);
  const Interpolation w = interpolation(points, q);
  EXPECT_EQ(w.index[0], 6);
  EXPECT_NEAR(w.weight[0], 1.0F, 1e-5F);  // on a known point, all the weight
  const Eigen::Matrix3Xf mid = Eigen::Vector3f(0.05F, 0.0F, 0.0F);
  const Interpolation m = interpolation(points, mid);
  EXPECT_NEAR(m.weight[0] + m.weight[1] + m.weight[2], 1.0F, 1e-5F);
  EXPECT_NEAR(m.weight[0], m.weight[1], 1e-4F);           // two points at the same distance
  EXPECT_EQ(sample_farthest(points, 30, 0).size(), 30U);  // more than there are: cyclic
}

TEST(Categories, SimilarCategoriesGetSimilarFeatures) {
  const CategoryFeatures& f = CategoryFeatures::standard();
  ASSERT_GT(f.dim(), 20);
  auto cosine = [&](const std::string& a, const std::string& b) {
    const std::vector<float> x = f.of(a), y = f.of(b);
    double dot = 0, nx = 0, ny = 0;
    for (std::size_t i = 0; i < x.size(); ++i) dot += x[i] * y[i], nx += x[i] * x[i], ny += y[i] * y[i];
    return dot / std::sqrt(nx * ny);
  };
  EXPECT_GT(cosine("mug", "cup"), cosine("mug", "keyboard"));
  EXPECT_GT(cosine("bowl", "plate"), cosine("bowl", "laptop"));
  // A word outside the table that WordNet knows lands near its kin.
  EXPECT_GT(cosine("goblet", "wine glass"), cosine("goblet", "keyboard"));
  const std::vector<float> unknown = f.of("qwertyzzz");
  EXPECT_TRUE(std::all_of(unknown.begin(), unknown.end(), [](float v) { return v == 0.0F; }));
}

TEST(Features, PointFeaturesAreRelativeToTheAnchor) {
  AnchorQuery anchor;
  anchor.center = {0.2F, 0.1F, 0.05F};
  anchor.size = {0.1F, 0.1F, 0.1F};
  Eigen::Matrix3Xf points(3, 2);
  points << 0.2F, 0.5F, 0.1F, 0.1F, 0.08F, 0.0F;
  const Eigen::MatrixXf f = point_features(points, anchor);
  ASSERT_EQ(f.rows(), kPointFeatureCount);
  EXPECT_NEAR(f(0, 0), 0.0F, 1e-6F);
  EXPECT_NEAR(f(2, 0), 0.03F, 1e-6F);
  EXPECT_EQ(f(4, 0), 1.0F);  // on the anchor
  EXPECT_NEAR(f(0, 1), 0.3F, 1e-6F);
  EXPECT_EQ(f(4, 1), 0.0F);  // on the table beside it
  const SceneFrame frame = scene_frame(grid_points(11, 0.1F));
  EXPECT_NEAR(frame.center.x(), 0.5F, 0.02F);
  EXPECT_NEAR(frame.scale, 0.5F, 0.03F);
}

TEST(Features, InstructionWordsAndBuckets) {
  EXPECT_EQ(instruction_words("Put the MUG left of the cereal-box, please!", 32),
            (std::vector<std::string>{"put", "the", "mug", "left", "of", "the", "cereal", "box", "please"}));
  EXPECT_EQ(instruction_words("one two three", 2), (std::vector<std::string>{"one", "two"}));
  EXPECT_TRUE(instruction_words(" 12 ,. ", 8).empty());
  const std::int64_t mug = word_bucket("mug", 64);
  EXPECT_EQ(word_bucket("mug", 64), mug);
  EXPECT_NE(word_bucket("bowl", 1024), word_bucket("mug", 1024));
  for (const char* w : {"a", "left", "zzzz", ""}) {
    EXPECT_GE(word_bucket(w, 8), 1);  // 0 is the padding
    EXPECT_LT(word_bucket(w, 8), 8);
  }
  EXPECT_THROW((void)word_bucket("mug", 1), InputError);
}

TEST(Features, ScenePointsTakeTheSmallestObjectAroundThem) {
  AnchorQuery plate, apple;
  plate.center = {0, 0, 0.01F};
  plate.size = {0.3F, 0.3F, 0.02F};
  apple.center = {0.05F, 0, 0.05F};
  apple.size = {0.08F, 0.08F, 0.08F};
  Eigen::Matrix3Xf points(3, 4);
  points << 0.05F, -0.1F, 0.5F, 0.0F,  //
      0.0F, 0.0F, 0.0F, 0.0F,          //
      0.06F, 0.02F, 0.0F, 0.0F;        // apple, plate, the table far off, under the plate's rim
  const std::vector<int> owner = object_of_points(points, {plate, apple});
  EXPECT_EQ(owner, (std::vector<int>{1, 0, -1, -1}));
  const Eigen::MatrixXf f = scene_point_features(points, owner);
  ASSERT_EQ(f.rows(), kScenePointFeatureCount);
  EXPECT_EQ(f(3, 0), 1.0F);
  EXPECT_EQ(f(3, 2), 0.0F);
  EXPECT_NEAR(f(2, 0), 0.06F, 1e-6F);
  EXPECT_THROW((void)scene_point_features(points, {0}), Error);
}

TEST(Blocks, SetAbstractionPropagationAndAttentionShapes) {
  torch::manual_seed(0);
  const torch::Tensor xyz = torch::rand({2, 64, 3});
  const torch::Tensor centres = torch::randint(0, 64, {2, 16}, torch::kInt64);
  const torch::Tensor groups = torch::randint(0, 64, {2, 16, 8}, torch::kInt64);
  SetAbstraction sa(4, Widths{16, 32}, 0.1);
  torch::Tensor centre_xyz;
  const torch::Tensor f = sa->forward(xyz, torch::rand({2, 64, 4}), centres, groups, &centre_xyz);
  EXPECT_EQ(f.sizes(), (std::vector<int64_t>{2, 16, 32}));
  EXPECT_EQ(centre_xyz.sizes(), (std::vector<int64_t>{2, 16, 3}));
  FeaturePropagation fp(32 + 4, Widths{24});
  const torch::Tensor w = torch::full({2, 64, 3}, 1.0 / 3);
  const torch::Tensor up =
      fp->forward(f, torch::randint(0, 16, {2, 64, 3}, torch::kInt64), w, torch::rand({2, 64, 4}));
  EXPECT_EQ(up.sizes(), (std::vector<int64_t>{2, 64, 24}));
  PerceiverBlock block(24, 4);
  const torch::Tensor latents = block->forward(torch::rand({2, 5, 24}), up);
  EXPECT_EQ(latents.sizes(), (std::vector<int64_t>{2, 5, 24}));
  // batch_gather picks rows per batch element.
  const torch::Tensor values = torch::arange(12, torch::kFloat32).view({2, 3, 2});
  const torch::Tensor picked = batch_gather(values, torch::tensor({{2}, {0}}, torch::kInt64));
  EXPECT_EQ(picked[0][0][0].item<float>(), 4.0F);
  EXPECT_EQ(picked[1][0][0].item<float>(), 6.0F);
  EXPECT_EQ(step_embedding(torch::rand({3}), 64).sizes(), (std::vector<int64_t>{3, 64}));
}

}  // namespace
}  // namespace gopla::nn
