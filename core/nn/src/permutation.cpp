// A seeded shuffle (permutation.hpp).
#include "permutation.hpp"

#include <numeric>
#include <utility>

#include "diffusion.hpp"

namespace gopla::nn {

std::vector<std::size_t> permutation(std::size_t n, std::uint64_t seed) {
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  GaussianSource random(seed);
  for (std::size_t i = n; i > 1; --i) {
    const auto j = static_cast<std::size_t>(random.uniform() * static_cast<double>(i)) % i;
    std::swap(order[i - 1], order[j]);
  }
  return order;
}

}  // namespace gopla::nn
