// Rng: the standard's mt19937_64 stream and draws of our own, the same everywhere.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include <array>

#include "gopla/datagen/rng.hpp"

namespace gopla::datagen {
namespace {

TEST(Rng, RawStreamIsTheStandardsMt19937_64) {
  Rng rng(5489);  // the default seed; the standard fixes the 10000th output
  std::uint64_t x = 0;
  for (int i = 0; i < 10000; ++i) x = rng.next();
  EXPECT_EQ(x, 9981545732273789042ULL);
}

TEST(Rng, DrawsAreInRangeAndReproducible) {
  Rng a(2024), b(2024);
  std::array<int, 7> counts{};
  for (int i = 0; i < 70000; ++i) {
    const double u = a.uniform();
    EXPECT_EQ(u, b.uniform());
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    const double v = a.uniform(0.2, 0.25);
    EXPECT_EQ(v, b.uniform(0.2, 0.25));
    ASSERT_GE(v, 0.2);
    ASSERT_LE(v, 0.25);
    const auto k = a.below(7);
    EXPECT_EQ(k, b.below(7));
    ASSERT_LT(k, 7u);
    ++counts[k];
  }
  for (int c : counts) EXPECT_NEAR(c, 10000, 500);
  EXPECT_THROW((void)a.below(0), std::invalid_argument);
  EXPECT_EQ(a.uniform(1.0, 1.0), 1.0);
}

TEST(Rng, BernoulliTakesOneDrawWhateverP) {
  Rng a(9), b(9), c(9);
  EXPECT_FALSE(a.bernoulli(0.0));
  EXPECT_TRUE(b.bernoulli(1.0));
  (void)c.next();
  EXPECT_EQ(a.next(), c.next());
  (void)b.next();
  EXPECT_EQ(b.next(), c.next());
}

TEST(Rng, DerivedSeedsAreStableAndDistinct) {
  EXPECT_EQ(Rng::derive(1, 2), Rng::derive(1, 2));
  EXPECT_NE(Rng::derive(1, 2), Rng::derive(1, 3));
  EXPECT_NE(Rng::derive(1, 2), Rng::derive(2, 2));
  // Fixed values: a change here changes every generated data set.
  EXPECT_EQ(Rng::derive(0, 0), 16294208416658607535ULL);
  Rng r(1);
  EXPECT_EQ(r.seed(), 1u);
  EXPECT_EQ(r.uniform(), 0.13387664401253263);
  EXPECT_EQ(r.below(1000), 462u);
}

// The planners' draws: normal deviates with the asked mean and spread, and
// weighted picks in proportion to the weights, the same from the same seed.
TEST(Rng, NormalAndWeightedPicks) {
  Rng r(7);
  double sum = 0, squares = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double x = r.normal(1.0, 0.5);
    sum += x;
    squares += (x - 1.0) * (x - 1.0);
  }
  EXPECT_NEAR(sum / n, 1.0, 0.02);
  EXPECT_NEAR(std::sqrt(squares / n), 0.5, 0.02);
  EXPECT_EQ(Rng(3).normal(0.0, 0.0), 0.0);

  const std::vector<double> weights{0.0, 1.0, 3.0, 0.0};
  std::vector<int> counts(weights.size(), 0);
  Rng p(11);
  const WeightedIndex pick(weights);
  for (int k = 0; k < n; ++k) ++counts[pick(p)];
  EXPECT_EQ(counts[0], 0);
  EXPECT_EQ(counts[3], 0);
  EXPECT_NEAR(static_cast<double>(counts[2]) / n, 0.75, 0.02);
  Rng a(5), b(5);
  for (int k = 0; k < 10; ++k) EXPECT_EQ(pick(a), pick(b));
  EXPECT_THROW((void)WeightedIndex({0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW((void)WeightedIndex({}), std::invalid_argument);
}

}  // namespace
}  // namespace gopla::datagen
