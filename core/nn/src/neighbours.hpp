// Sampling and neighbour indices of the PointNet++ layers, in plain C++: they
// need no gradient, and written in tensor ops they cost more than the network
// on 2 cores (DESIGN §8). Brute force: at 2048 points and 256 centres it is
// ~1 ms, below what a k-d tree saves.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace gopla::nn {

// Row-major (queries × k) indices into `points` of the k nearest points of each query.
[[nodiscard]] std::vector<std::int64_t> nearest(const Eigen::Matrix3Xf& points,
                                                const Eigen::Matrix3Xf& queries, int k);

// PointNet++ ball query: for each query, the first k points (by index) within
// `radius`, the row padded with its first hit; the nearest point when none is
// that close. Row-major (queries × k).
[[nodiscard]] std::vector<std::int64_t> ball_query(const Eigen::Matrix3Xf& points,
                                                   const Eigen::Matrix3Xf& queries, float radius, int k);

// Feature propagation: the 3 nearest `known` points of each query and their
// normalised inverse-distance weights, both row-major (queries × 3).
struct Interpolation {
  std::vector<std::int64_t> index;
  std::vector<float> weight;
};
[[nodiscard]] Interpolation interpolation(const Eigen::Matrix3Xf& known, const Eigen::Matrix3Xf& queries);

// Columns `index` of `points`.
[[nodiscard]] Eigen::Matrix3Xf gather(const Eigen::Matrix3Xf& points, const std::vector<std::int64_t>& index);

// Farthest-point sampling (geometry::farthest_point_sample) as int64 indices;
// when `points` has fewer than `count`, the indices repeat cyclically.
[[nodiscard]] std::vector<std::int64_t> sample_farthest(const Eigen::Matrix3Xf& points, int count,
                                                        std::uint64_t seed);

}  // namespace gopla::nn
