// Euclidean clustering of object points (PCL), behind a PCL-free interface.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace gopla::plugins::euclidean_clusters {

struct ClusterOptions {
  double tolerance = 0.02;  // m: points closer than this join one cluster
  // m: cluster a voxel grid of this leaf size, then give every point the label
  // of its nearest voxel centroid (0 = cluster the points themselves).
  double voxel = 0.005;
  long min_points = 100;     // clusters with fewer (original) points are dropped
  long max_points = 200000;  // and with more
};

// One label per point: 0 = in no kept cluster, 1, 2, ... = the clusters by
// decreasing point count.
[[nodiscard]] std::vector<int> euclidean_cluster_labels(const Eigen::Matrix3Xf& points,
                                                        const ClusterOptions& options);

}  // namespace gopla::plugins::euclidean_clusters
