// The random-number policy of gopla, for the data generator and the planners
// alike: one std::mt19937_64 seeded explicitly by the caller, no global
// state, and draws computed here from the engine's raw 64-bit output
// (std::*_distribution differ between standard libraries; mt19937_64 itself
// is fully specified by the standard). The same seed gives the same draws
// with every standard library.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

namespace gopla {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : seed_(seed), engine_(seed) {}

  [[nodiscard]] std::uint64_t seed() const { return seed_; }

  // The engine's next raw 64-bit output.
  std::uint64_t next() { return engine_(); }

  // Uniform in [0, 1): the top 53 bits of one draw times 2^-53.
  double uniform();
  // Uniform in [lo, hi] (one draw; lo when hi <= lo).
  double uniform(double lo, double hi);
  // Uniform integer in [0, n), unbiased (rejection of the low 2^64 mod n
  // values: usually one draw). Throws std::invalid_argument for n = 0.
  std::uint64_t below(std::uint64_t n);
  // True with probability p: uniform() < p. Always exactly one draw, so the
  // stream does not depend on p (p <= 0: never true; p >= 1: always).
  bool bernoulli(double p);
  // Normal with mean `mean` and deviation `sigma` (Box-Muller from two
  // uniform draws: always two, so the stream does not depend on the values).
  double normal(double mean, double sigma);

  // A seed for an independent sub-stream (`stream` = object id, sample
  // number, ...): SplitMix64 of the two. Draws nothing.
  [[nodiscard]] static std::uint64_t derive(std::uint64_t seed, std::uint64_t stream);

 private:
  std::uint64_t seed_;
  std::mt19937_64 engine_;
};

// Indices drawn with probability proportional to their weights (negative
// ones count as zero): the running sums made once, one uniform draw and a
// binary search per pick, so that drawing hundreds of hypotheses from a map
// of thousands of points stays cheap. Throws std::invalid_argument when the
// weights do not sum to a positive number.
class WeightedIndex {
 public:
  explicit WeightedIndex(const std::vector<double>& weights);
  std::size_t operator()(Rng& rng) const;

 private:
  std::vector<double> cumulative_;
  std::size_t last_ = 0;  // the last index of positive weight (rounding at the top end)
};

}  // namespace gopla
