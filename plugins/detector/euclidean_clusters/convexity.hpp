// Segmentation of object points by local convexity (PCL's supervoxels and
// LCCP, Stein et al. CVPR 2014), behind a PCL-free interface: touching
// objects meet at concave edges, so they come apart where Euclidean
// clustering merges them.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace gopla::plugins::euclidean_clusters {

struct ConvexityOptions {
  double voxel = 0.0075;           // m: supervoxel grid (pcl::SupervoxelClustering voxel resolution)
  double seed = 0.03;              // m: supervoxel seed spacing
  double colour_importance = 0.0;  // supervoxel distance weights (PCL's example defaults)
  double spatial_importance = 1.0;
  double normal_importance = 4.0;
  double concavity_tolerance = 10.0;  // degrees: a concave edge flatter than this still joins
  double smoothness = 0.1;            // LCCP smoothness check threshold
  long min_points = 100;              // segments with fewer (original) points are dropped
  long max_points = 200000;           // and with more
};

// One label per point: 0 = in no kept segment, 1, 2, ... = the segments by
// decreasing point count. `rgb` is empty or one colour per point.
[[nodiscard]] std::vector<int> convex_segment_labels(
    const Eigen::Matrix3Xf& points, const Eigen::Matrix<std::uint8_t, 3, Eigen::Dynamic>& rgb,
    const ConvexityOptions& options);

}  // namespace gopla::plugins::euclidean_clusters
