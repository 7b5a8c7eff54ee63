// Rng: platform-independent draws from mt19937_64's raw output.
#include "gopla/types/rng.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <stdexcept>

namespace gopla {

double Rng::uniform() {
  return static_cast<double>(next() >> 11) * 0x1.0p-53;
}

double Rng::uniform(double lo, double hi) {
  const double u = uniform();
  if (!(hi > lo)) return lo;
  const double x = lo + (hi - lo) * u;
  return x > hi ? hi : x;  // rounding
}

std::uint64_t Rng::below(std::uint64_t n) {
  if (n == 0) throw std::invalid_argument("Rng::below(0)");
  // 2^64 mod n, computed in 64 bits: (2^64 - n) mod n.
  const std::uint64_t threshold = (0 - n) % n;
  for (;;) {
    const std::uint64_t r = next();
    if (r >= threshold) return r % n;
  }
}

bool Rng::bernoulli(double p) {
  return uniform() < p;
}

double Rng::normal(double mean, double sigma) {
  const double u1 = 1.0 - uniform();  // (0, 1]: the log stays finite
  const double u2 = uniform();
  return mean + sigma * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

WeightedIndex::WeightedIndex(const std::vector<double>& weights) {
  cumulative_.reserve(weights.size());
  double sum = 0;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (weights[i] > 0) {
      sum += weights[i];
      last_ = i;
    }
    cumulative_.push_back(sum);
  }
  if (!(sum > 0)) throw std::invalid_argument("WeightedIndex: the weights do not sum to a positive number");
}

std::size_t WeightedIndex::operator()(Rng& rng) const {
  const double target = rng.uniform() * cumulative_.back();
  // The first running sum above the target: an index of positive weight.
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), target);
  return it == cumulative_.end() ? last_ : static_cast<std::size_t>(it - cumulative_.begin());
}

std::uint64_t Rng::derive(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

}  // namespace gopla
