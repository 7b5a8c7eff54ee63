#include "clustering.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <numeric>
#include <unordered_map>

#include <pcl/filters/voxel_grid.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

namespace gopla::plugins::euclidean_clusters {

std::vector<int> euclidean_cluster_labels(const Eigen::Matrix3Xf& points, const ClusterOptions& options) {
  const auto n = static_cast<std::size_t>(points.cols());
  std::vector<int> labels(n, 0);
  if (n == 0) return labels;
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = points.col(static_cast<Eigen::Index>(i));
    (*cloud)[i] = pcl::PointXYZ(c.x(), c.y(), c.z());
  }

  // A 5 mm grid keeps a 2 cm neighbourhood at tens of points instead of the
  // hundreds a Kinect-class frame has at table distance.
  pcl::PointCloud<pcl::PointXYZ>::Ptr seeds = cloud;
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  if (options.voxel > 0) {
    seeds = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    grid.setInputCloud(cloud);
    const auto leaf = static_cast<float>(options.voxel);
    grid.setLeafSize(leaf, leaf, leaf);
    grid.filter(*seeds);
  }

  auto tree = std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
  tree->setInputCloud(seeds);
  std::vector<pcl::PointIndices> clusters;
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> extraction;
  extraction.setClusterTolerance(options.tolerance);
  extraction.setMinClusterSize(1);  // sizes are judged on the original points below
  extraction.setMaxClusterSize(std::numeric_limits<int>::max());
  extraction.setSearchMethod(tree);
  extraction.setInputCloud(seeds);
  extraction.extract(clusters);

  std::vector<int> seed_cluster(seeds->size(), -1);
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    for (const int i : clusters[c].indices) seed_cluster[static_cast<std::size_t>(i)] = static_cast<int>(c);
  }
  std::vector<int> point_cluster(n, -1);
  if (seeds == cloud) {
    point_cluster = seed_cluster;
  } else {
    // Every point takes the cluster of its voxel: a voxel's centroid lies in the
    // voxel, so the centroids' grid cells name the voxels (one hash look-up a
    // point; a k-d tree query a point took 250 ms for 50k points).
    auto key = [&](const pcl::PointXYZ& p) {
      const Eigen::Vector3i g = grid.getGridCoordinates(p.x, p.y, p.z);
      constexpr std::int64_t kBias = 1 << 20, kMask = (1 << 21) - 1;
      return ((g.x() + kBias) & kMask) << 42 | ((g.y() + kBias) & kMask) << 21 | ((g.z() + kBias) & kMask);
    };
    std::unordered_map<std::int64_t, int> voxel_seed;
    voxel_seed.reserve(seeds->size());
    for (std::size_t s = 0; s < seeds->size(); ++s) voxel_seed.emplace(key((*seeds)[s]), static_cast<int>(s));
    pcl::KdTreeFLANN<pcl::PointXYZ> nearest;  // for the rare centroid rounded into a neighbouring cell
    bool nearest_ready = false;
    pcl::Indices found(1);
    std::vector<float> sq(1);
    const double max_sq = options.tolerance * options.tolerance;
    for (std::size_t i = 0; i < n; ++i) {
      if (const auto it = voxel_seed.find(key((*cloud)[i])); it != voxel_seed.end()) {
        point_cluster[i] = seed_cluster[static_cast<std::size_t>(it->second)];
        continue;
      }
      if (!nearest_ready) nearest.setInputCloud(seeds), nearest_ready = true;
      if (nearest.nearestKSearch((*cloud)[i], 1, found, sq) == 1 && sq[0] <= max_sq)
        point_cluster[i] = seed_cluster[static_cast<std::size_t>(found[0])];
    }
  }

  std::vector<long> count(clusters.size(), 0);
  for (const int c : point_cluster) {
    if (c >= 0) ++count[static_cast<std::size_t>(c)];
  }
  std::vector<std::size_t> order(clusters.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return count[a] > count[b]; });
  std::vector<int> rank(clusters.size(), 0);
  int next = 1;
  for (const std::size_t c : order) {
    if (count[c] >= options.min_points && count[c] <= options.max_points) rank[c] = next++;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (point_cluster[i] >= 0) labels[i] = rank[static_cast<std::size_t>(point_cluster[i])];
  }
  return labels;
}

}  // namespace gopla::plugins::euclidean_clusters
