// Cosine schedule and noise source (diffusion.hpp).
#include "diffusion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gopla::nn {

CosineSchedule::CosineSchedule(int steps, double offset) : steps_(std::max(steps, 1)) {
  auto f = [&](int t) {
    const double x = (static_cast<double>(t) / steps_ + offset) / (1 + offset) * std::numbers::pi / 2;
    return std::cos(x) * std::cos(x);
  };
  alpha_bar_.resize(static_cast<std::size_t>(steps_) + 1);
  alpha_bar_[0] = 1;
  for (int t = 1; t <= steps_; ++t) {
    const double beta = std::min(1 - f(t) / f(t - 1), 0.999);
    alpha_bar_[static_cast<std::size_t>(t)] = alpha_bar_[static_cast<std::size_t>(t) - 1] * (1 - beta);
  }
}

std::vector<int> CosineSchedule::strided(int count) const {
  count = std::clamp(count, 1, steps_);
  std::vector<int> out;
  for (int i = 0; i < count; ++i) {
    const int t = static_cast<int>(
        std::lround(steps_ - static_cast<double>(i) * (steps_ - 1) / std::max(count - 1, 1)));
    if (out.empty() || t < out.back()) out.push_back(std::max(t, 1));
  }
  return out;
}

double GaussianSource::uniform() {
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return (static_cast<double>(z >> 11) + 0.5) / 9007199254740992.0;
}

double GaussianSource::next() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  const double r = std::sqrt(-2 * std::log(uniform())), a = 2 * std::numbers::pi * uniform();
  spare_ = r * std::sin(a);
  has_spare_ = true;
  return r * std::cos(a);
}

}  // namespace gopla::nn
