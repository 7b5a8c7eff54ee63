#include "convexity.hpp"

#include <algorithm>
#include <map>
#include <numeric>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/segmentation/lccp_segmentation.h>
#include <pcl/segmentation/supervoxel_clustering.h>

namespace gopla::plugins::euclidean_clusters {

std::vector<int> convex_segment_labels(const Eigen::Matrix3Xf& points,
                                       const Eigen::Matrix<std::uint8_t, 3, Eigen::Dynamic>& rgb,
                                       const ConvexityOptions& options) {
  using Point = pcl::PointXYZRGBA;
  const auto n = static_cast<std::size_t>(points.cols());
  std::vector<int> labels(n, 0);
  if (n == 0) return labels;
  const bool colours = rgb.cols() == points.cols();
  auto cloud = std::make_shared<pcl::PointCloud<Point>>();
  cloud->resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    Point& p = (*cloud)[i];
    p.x = points(0, k);
    p.y = points(1, k);
    p.z = points(2, k);
    p.r = colours ? rgb(0, k) : 128;
    p.g = colours ? rgb(1, k) : 128;
    p.b = colours ? rgb(2, k) : 128;
    p.a = 255;
  }

  // The frame is not organised any more (only the object points are given):
  // no single-camera transform, the octree works in metric space.
  pcl::SupervoxelClustering<Point> supervoxels(static_cast<float>(options.voxel),
                                               static_cast<float>(options.seed));
  supervoxels.setUseSingleCameraTransform(false);
  supervoxels.setInputCloud(cloud);
  supervoxels.setColorImportance(static_cast<float>(options.colour_importance));
  supervoxels.setSpatialImportance(static_cast<float>(options.spatial_importance));
  supervoxels.setNormalImportance(static_cast<float>(options.normal_importance));
  std::map<std::uint32_t, pcl::Supervoxel<Point>::Ptr> clusters;
  supervoxels.extract(clusters);
  if (clusters.empty()) return labels;
  std::multimap<std::uint32_t, std::uint32_t> adjacency;
  supervoxels.getSupervoxelAdjacency(adjacency);

  pcl::LCCPSegmentation<Point> lccp;
  lccp.setConcavityToleranceThreshold(static_cast<float>(options.concavity_tolerance));
  lccp.setSanityCheck(true);
  lccp.setSmoothnessCheck(true, static_cast<float>(options.voxel), static_cast<float>(options.seed),
                          static_cast<float>(options.smoothness));
  lccp.setKFactor(0);
  lccp.setInputSupervoxels(clusters, adjacency);
  lccp.setMinSegmentSize(0);
  lccp.segment();
  pcl::PointCloud<pcl::PointXYZL>::Ptr labelled = supervoxels.getLabeledCloud();
  lccp.relabelCloud(*labelled);
  if (labelled->size() != n) return labels;  // PCL keeps the input's order and size

  // Segments by decreasing size among those within the size limits.
  std::map<std::uint32_t, long> size;
  for (const pcl::PointXYZL& p : *labelled)
    if (p.label != 0) ++size[p.label];
  std::vector<std::pair<long, std::uint32_t>> kept;
  for (const auto& [label, count] : size)
    if (count >= options.min_points && count <= options.max_points) kept.emplace_back(count, label);
  std::stable_sort(kept.begin(), kept.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::map<std::uint32_t, int> rank;
  for (std::size_t r = 0; r < kept.size(); ++r) rank[kept[r].second] = static_cast<int>(r) + 1;
  for (std::size_t i = 0; i < n; ++i) {
    const auto it = rank.find((*labelled)[i].label);
    if (it != rank.end()) labels[i] = it->second;
  }
  return labels;
}

}  // namespace gopla::plugins::euclidean_clusters
