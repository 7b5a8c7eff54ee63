// The diffusion schedule of the pose planner: the cosine schedule of ᾱ over K
// steps (Nichol & Dhariwal), the strided steps of DDIM-style sampling, and a
// portable Gaussian source (the same noise from the same seed everywhere).
#pragma once

#include <cstdint>
#include <vector>

namespace gopla::nn {

class CosineSchedule {
 public:
  explicit CosineSchedule(int steps, double offset = 0.008);

  [[nodiscard]] int steps() const { return steps_; }
  // ᾱ_t for t in [0, K]: 1 at t = 0, decreasing, ᾱ_K > 0 (β clipped to 0.999).
  [[nodiscard]] double alpha_bar(int t) const { return alpha_bar_.at(static_cast<std::size_t>(t)); }
  // `count` steps from K down to 1, evenly strided (count clamped to [1, K]).
  [[nodiscard]] std::vector<int> strided(int count) const;

 private:
  int steps_;
  std::vector<double> alpha_bar_;
};

// Standard normal numbers from SplitMix64 + Box–Muller.
class GaussianSource {
 public:
  explicit GaussianSource(std::uint64_t seed) : state_(seed) {}
  double next();
  double uniform();  // in (0, 1)

 private:
  std::uint64_t state_;
  bool has_spare_ = false;
  double spare_ = 0;
};

}  // namespace gopla::nn
