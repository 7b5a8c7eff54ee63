// Neighbour indices of the PointNet++ layers (neighbours.hpp).
#include "neighbours.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

#include "gopla/geometry/sampling.hpp"

namespace gopla::nn {

std::vector<std::int64_t> nearest(const Eigen::Matrix3Xf& points, const Eigen::Matrix3Xf& queries, int k) {
  const Eigen::Index n = points.cols();
  const int kk = std::min<int>(k, static_cast<int>(n));
  std::vector<std::int64_t> out(static_cast<std::size_t>(queries.cols()) * static_cast<std::size_t>(k));
  std::vector<std::pair<float, std::int64_t>> d(static_cast<std::size_t>(n));
  for (Eigen::Index q = 0; q < queries.cols(); ++q) {
    for (Eigen::Index i = 0; i < n; ++i)
      d[static_cast<std::size_t>(i)] = {(points.col(i) - queries.col(q)).squaredNorm(), i};
    std::partial_sort(d.begin(), d.begin() + kk, d.end());
    for (int j = 0; j < k; ++j)
      out[static_cast<std::size_t>(q) * static_cast<std::size_t>(k) + static_cast<std::size_t>(j)] =
          d[static_cast<std::size_t>(j % std::max(kk, 1))].second;
  }
  return out;
}

std::vector<std::int64_t> ball_query(const Eigen::Matrix3Xf& points, const Eigen::Matrix3Xf& queries,
                                     float radius, int k) {
  const float r2 = radius * radius;
  std::vector<std::int64_t> out(static_cast<std::size_t>(queries.cols()) * static_cast<std::size_t>(k));
  for (Eigen::Index q = 0; q < queries.cols(); ++q) {
    std::int64_t* row = out.data() + q * k;
    int found = 0;
    float best = std::numeric_limits<float>::max();
    std::int64_t best_index = 0;
    for (Eigen::Index i = 0; i < points.cols() && found < k; ++i) {
      const float d = (points.col(i) - queries.col(q)).squaredNorm();
      if (d <= r2) row[found++] = i;
      if (d < best) best = d, best_index = i;
    }
    if (found == 0) row[found++] = best_index;
    for (int j = found; j < k; ++j) row[j] = row[0];
  }
  return out;
}

Interpolation interpolation(const Eigen::Matrix3Xf& known, const Eigen::Matrix3Xf& queries) {
  Interpolation out;
  out.index = nearest(known, queries, 3);
  out.weight.resize(out.index.size());
  for (Eigen::Index q = 0; q < queries.cols(); ++q) {
    float sum = 0;
    for (int j = 0; j < 3; ++j) {
      const auto at = static_cast<std::size_t>(q * 3 + j);
      const float d = (known.col(out.index[at]) - queries.col(q)).norm();
      out.weight[at] = 1.0F / (d + 1e-8F);
      sum += out.weight[at];
    }
    for (int j = 0; j < 3; ++j) out.weight[static_cast<std::size_t>(q * 3 + j)] /= sum;
  }
  return out;
}

Eigen::Matrix3Xf gather(const Eigen::Matrix3Xf& points, const std::vector<std::int64_t>& index) {
  Eigen::Matrix3Xf out(3, static_cast<Eigen::Index>(index.size()));
  for (std::size_t i = 0; i < index.size(); ++i) out.col(static_cast<Eigen::Index>(i)) = points.col(index[i]);
  return out;
}

std::vector<std::int64_t> sample_farthest(const Eigen::Matrix3Xf& points, int count, std::uint64_t seed) {
  const std::vector<Eigen::Index> picked = geometry::farthest_point_sample(points, count, seed);
  std::vector<std::int64_t> out(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i)
    out[static_cast<std::size_t>(i)] = picked[static_cast<std::size_t>(i) % picked.size()];
  return out;
}

}  // namespace gopla::nn
