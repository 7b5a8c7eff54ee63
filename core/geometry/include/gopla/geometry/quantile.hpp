// The q-quantile of a sample (nearest rank, 0 <= q <= 1): the robust
// extents and heights the descriptors, the detectors' support extent and the
// recogniser's training copies measure alike. `values` must not be empty;
// it is taken by value because nth_element reorders it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace gopla::geometry {

[[nodiscard]] inline double quantile(std::vector<double> values, double q) {
  const auto k = static_cast<std::ptrdiff_t>(std::lround(q * static_cast<double>(values.size() - 1)));
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[static_cast<std::size_t>(k)];
}

}  // namespace gopla::geometry
