// A seeded shuffle, the same on every platform: the training loop's split and
// batches and the mapper's decoded query points draw from it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace gopla::nn {

// A permutation of 0..n-1 from `seed` (Fisher–Yates on SplitMix64).
[[nodiscard]] std::vector<std::size_t> permutation(std::size_t n, std::uint64_t seed);

}  // namespace gopla::nn
