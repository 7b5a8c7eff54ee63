// Portable random draws for everything that must be deterministic from a seed
// (procedural meshes, surface samples, depth noise): std::mt19937_64 is
// specified bit-exactly, the standard distributions are not, so the draws are
// made here from its raw output.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <string_view>

namespace gopla::geometry::detail {

class RandomDraw {
 public:
  explicit RandomDraw(std::uint64_t seed) : engine_(seed) {}

  // Uniform in [0, 1).
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  float uniformf(float lo, float hi) { return static_cast<float>(uniform(lo, hi)); }
  // Uniform integer in [lo, hi].
  int integer(int lo, int hi) { return lo + static_cast<int>(unit() * static_cast<double>(hi - lo + 1)); }
  bool chance(double p) { return unit() < p; }
  // Standard normal (Box-Muller).
  double normal() {
    const double u1 = 1.0 - unit();  // (0, 1]
    const double u2 = unit();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.14159265358979323846 * u2);
  }
  std::mt19937_64& engine() { return engine_; }

 private:
  std::mt19937_64 engine_;
};

// FNV-1a: a stable hash of a name, to give each category its own stream.
inline std::uint64_t stable_hash(std::string_view text) {
  std::uint64_t h = 14695981039346656037ull;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace gopla::geometry::detail
