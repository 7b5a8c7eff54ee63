// Voxel down-sampling and farthest-point sampling.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "gopla/geometry/sampling.hpp"
#include "gopla/kernel/error.hpp"

namespace {

using Eigen::Index;
using gopla::geometry::farthest_point_sample;

// The textbook loop: squared distances in float, lowest index on ties, chosen
// points never again.
std::vector<Index> naive_fps(const Eigen::Matrix3Xf& p, Index count, Index first) {
  std::vector<float> d(static_cast<std::size_t>(p.cols()), std::numeric_limits<float>::infinity());
  std::vector<Index> out{first};
  Index chosen = first;
  while (static_cast<Index>(out.size()) < count) {
    d[static_cast<std::size_t>(chosen)] = -1;
    const float sx = p(0, chosen), sy = p(1, chosen), sz = p(2, chosen);
    Index best = 0;
    float best_d = -std::numeric_limits<float>::infinity();
    for (Index i = 0; i < p.cols(); ++i) {
      const float dx = p(0, i) - sx, dy = p(1, i) - sy, dz = p(2, i) - sz;
      const float dd = dx * dx + dy * dy + dz * dz;
      auto& di = d[static_cast<std::size_t>(i)];
      di = di < dd ? di : dd;
      if (di > best_d) {
        best_d = di;
        best = i;
      }
    }
    chosen = best;
    out.push_back(chosen);
  }
  return out;
}

Eigen::Matrix3Xf random_points(Index n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  Eigen::Matrix3Xf p(3, n);
  for (Index i = 0; i < n; ++i) p.col(i) << u(rng), u(rng), 0.3f * u(rng);
  return p;
}

// Largest distance from any point to its nearest sample (the covering radius).
double covering_radius(const Eigen::Matrix3Xf& p, const std::vector<Index>& samples) {
  double worst = 0;
  for (Index i = 0; i < p.cols(); ++i) {
    double nearest = std::numeric_limits<double>::infinity();
    for (Index s : samples)
      nearest = std::min(nearest, static_cast<double>((p.col(i) - p.col(s)).squaredNorm()));
    worst = std::max(worst, nearest);
  }
  return std::sqrt(worst);
}

TEST(FarthestPointSample, MatchesTheNaiveLoopExactly) {
  for (unsigned seed : {1U, 2U, 3U}) {
    const Eigen::Matrix3Xf p = random_points(3000 + 517 * seed, seed);
    const auto fast = farthest_point_sample(p, 300, seed);
    const auto slow = naive_fps(p, 300, gopla::geometry::farthest_point_first_index(p.cols(), seed));
    EXPECT_EQ(fast, slow) << "seed " << seed;
  }
}

TEST(FarthestPointSample, MatchesTheNaiveLoopOnTiesAndDuplicates) {
  // A lattice (many equal distances) with every point twice: ties everywhere,
  // and more samples than distinct points.
  Eigen::Matrix3Xf p(3, 2 * 6 * 6 * 3);
  Index k = 0;
  for (int copy = 0; copy < 2; ++copy) {
    for (int z = 0; z < 3; ++z) {
      for (int y = 0; y < 6; ++y) {
        for (int x = 0; x < 6; ++x) p.col(k++) << 0.1f * x, 0.1f * y, 0.1f * z;
      }
    }
  }
  const auto fast = farthest_point_sample(p, 150, 5);
  EXPECT_EQ(fast, naive_fps(p, 150, gopla::geometry::farthest_point_first_index(p.cols(), 5)));
  EXPECT_EQ(std::set<Index>(fast.begin(), fast.end()).size(), fast.size()) << "an index chosen twice";
}

TEST(FarthestPointSample, CoversBetterThanARandomSubset) {
  const Eigen::Matrix3Xf p = random_points(4000, 11);
  const Index k = 64;
  const auto fps = farthest_point_sample(p, k, 0);
  std::mt19937 rng(3);
  std::vector<Index> all(static_cast<std::size_t>(p.cols()));
  std::iota(all.begin(), all.end(), Index{0});
  for (int trial = 0; trial < 5; ++trial) {
    std::shuffle(all.begin(), all.end(), rng);
    const std::vector<Index> random(all.begin(), all.begin() + k);
    EXPECT_LE(covering_radius(p, fps), covering_radius(p, random));
  }
  // FPS is a 2-approximation of the best k-centre radius; on a 2 x 2 x 0.6 box
  // 64 centres need a radius of at least ~ sqrt(2*2/64)/2.
  EXPECT_LT(covering_radius(p, fps), 0.6);
}

TEST(FarthestPointSample, EdgeCases) {
  const Eigen::Matrix3Xf p = random_points(10, 4);
  EXPECT_TRUE(farthest_point_sample(p, 0).empty());
  EXPECT_EQ(farthest_point_sample(p, 10).size(), 10U);
  EXPECT_EQ(farthest_point_sample(p, 25), (std::vector<Index>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
  EXPECT_EQ(farthest_point_sample(p, 3, 9), farthest_point_sample(p, 3, 9)) << "deterministic";
  EXPECT_TRUE(farthest_point_sample(Eigen::Matrix3Xf(3, 0), 5).empty());
  Eigen::Matrix3Xf bad = p;
  bad(1, 4) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW((void)farthest_point_sample(bad, 3), gopla::InputError);
}

TEST(VoxelDownsample, OnePointPerVoxelAtTheCentroid) {
  // 2 x 2 voxels of 0.1 m (the grid starts at the minimum point), 4 points each.
  const float offsets[4] = {0.01f, 0.03f, 0.06f, 0.09f};  // the third is nearest their mean
  gopla::PointCloud cloud;
  cloud.xyz.resize(3, 16);
  cloud.instance.resize(16);
  cloud.rgb.resize(3, 16);
  Eigen::VectorXf score(16);
  Index k = 0;
  for (int vy = 0; vy < 2; ++vy) {
    for (int vx = 0; vx < 2; ++vx) {
      for (int j = 0; j < 4; ++j) {
        cloud.xyz.col(k) << 0.1f * vx + offsets[j], 0.05f + 0.12f * vy, 0.05f;
        cloud.instance(k) = 10 * vx + vy + (j == 2 ? 100 : 0);
        cloud.rgb.col(k).setConstant(static_cast<std::uint8_t>(k));
        score(k) = static_cast<float>(k);
        ++k;
      }
    }
  }
  cloud.set_field("score", score);
  const gopla::PointCloud out = gopla::geometry::voxel_downsample(cloud, 0.1f);
  ASSERT_EQ(out.size(), 4);
  ASSERT_TRUE(out.has_instance());
  ASSERT_TRUE(out.has_rgb());
  ASSERT_NE(out.field("score"), nullptr);
  const int order[4] = {0, 10, 1, 11};  // x fastest, then y
  for (Index v = 0; v < 4; ++v) {
    EXPECT_EQ(out.instance(v), 100 + order[v]) << "the attributes of the point nearest the centroid";
    const int vx = order[v] / 10, vy = order[v] % 10;
    EXPECT_NEAR(out.xyz(0, v), 0.1f * vx + 0.0475f, 1e-6);
    EXPECT_NEAR(out.xyz(1, v), 0.05f + 0.12f * vy, 1e-6);
    EXPECT_NEAR((*out.field("score"))(v), 4 * (2 * vy + vx) + 2, 1e-6);
    EXPECT_EQ(out.rgb(0, v), 4 * (2 * vy + vx) + 2);
  }
  EXPECT_THROW((void)gopla::geometry::voxel_downsample(cloud, 0.0f), gopla::InputError);
  EXPECT_THROW((void)gopla::geometry::voxel_downsample(cloud, 1e-9f), gopla::InputError);
}

}  // namespace
