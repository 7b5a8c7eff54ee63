// Down-sampling of point sets.
#pragma once

#include <cstdint>
#include <vector>

#include "gopla/types/point_cloud.hpp"

namespace gopla::geometry {

// One point per occupied voxel (the centroid; colour and instance of the
// point nearest to it).
[[nodiscard]] PointCloud voxel_downsample(const PointCloud& cloud, float voxel);

// Exact farthest-point sampling: indices of `count` points, the first chosen
// by `seed` (deterministic). Returns all indices when count >= size.
[[nodiscard]] std::vector<Eigen::Index> farthest_point_sample(const Eigen::Matrix3Xf& points, Eigen::Index count,
                                                              std::uint64_t seed = 0);

}  // namespace gopla::geometry
