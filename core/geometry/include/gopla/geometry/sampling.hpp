// Down-sampling of point sets.
#pragma once

#include <cstdint>
#include <vector>

#include "gopla/types/point_cloud.hpp"

namespace gopla::geometry {

// One point per occupied voxel of edge `voxel` (metres; the grid starts at the
// cloud's minimum corner): the centroid of the voxel's points, with the colour,
// instance and named fields of the point nearest to it. Points come out in
// voxel order (z-major, then y, then x); non-finite points are dropped. A radix-
// sorted grid, not PCL's VoxelGrid: measured 2x faster on an mOSD frame (7 ms
// against 15 ms at 1 cm), with no copy into a PCL cloud. Throws InputError when
// `voxel` is not positive or so small that the extent needs over 2^32 voxels.
[[nodiscard]] PointCloud voxel_downsample(const PointCloud& cloud, float voxel);

// Exact farthest-point sampling: indices of `count` distinct points. The first
// is farthest_point_first_index(size, seed); each next one is the point
// farthest (squared distance in float) from those chosen so far, the lowest
// index on ties -- the same answer as the naive O(N·count) loop. Fast because
// points are grouped along a Morton curve into blocks (and groups of blocks)
// with bounding boxes, and a box is skipped when it is farther from the new
// sample than its farthest point is from the samples so far. Single-threaded;
// keeps its work arrays per thread between calls (page faults cost more than
// the sampling on the test machine). Returns 0..size-1 in order when
// count >= size, nothing when count <= 0. Throws InputError on a non-finite point.
[[nodiscard]] std::vector<Eigen::Index> farthest_point_sample(const Eigen::Matrix3Xf& points,
                                                              Eigen::Index count, std::uint64_t seed = 0);

// The index farthest_point_sample starts from: SplitMix64(seed) modulo size.
[[nodiscard]] Eigen::Index farthest_point_first_index(Eigen::Index size, std::uint64_t seed);

}  // namespace gopla::geometry
