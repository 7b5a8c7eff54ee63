// Object surface points against the scene cloud with a tolerance, on a PCL
// k-d tree (FLANN).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

#include "volume/collision_world.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::geometry {

namespace detail {

// A coarse occupancy grid in front of the k-d tree: a cell is marked when it
// or one of its 26 neighbours holds a point, so a query point in an unmarked
// cell has no point within one cell size and needs no search. Most object
// points of most candidate poses are in free space; FLANN's per-query cost
// (about 1.5 us here) then dominates, and this cuts it to one lookup.
struct NearGrid {
  static constexpr float kCell =
      0.0101f;  // metres (covers the default 1 cm tolerance), unless the cloud is huge
  static constexpr std::size_t kMaxCells = std::size_t{1} << 23;
  float cell = kCell;
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  Eigen::Vector3i dims = Eigen::Vector3i::Zero();
  std::vector<std::uint8_t> near;

  void build(const pcl::PointCloud<pcl::PointXYZ>& points, const Eigen::AlignedBox3f& bounds) {
    const Eigen::Vector3f extent = bounds.sizes();
    while (true) {
      dims = ((extent / cell).array().floor().cast<int>() + 3).matrix();  // one free cell each side
      if (static_cast<double>(dims.x()) * dims.y() * dims.z() <= static_cast<double>(kMaxCells)) break;
      cell *= 2;
    }
    origin = bounds.min() - Eigen::Vector3f::Constant(cell);
    std::vector<std::uint8_t> occupied(static_cast<std::size_t>(dims.x()) * dims.y() * dims.z(), 0);
    for (const pcl::PointXYZ& p : points) occupied[cell_of(Eigen::Vector3f(p.x, p.y, p.z))] = 1;
    near = occupied;
    // Dilate by one cell along each axis in turn (separable 3x3x3 maximum).
    const std::size_t stride[3] = {1, static_cast<std::size_t>(dims.x()),
                                   static_cast<std::size_t>(dims.x()) * dims.y()};
    for (int axis = 0; axis < 3; ++axis) {
      std::vector<std::uint8_t> source = near;
      for (int z = 0; z < dims.z(); ++z) {
        for (int y = 0; y < dims.y(); ++y) {
          for (int x = 0; x < dims.x(); ++x) {
            const int c[3] = {x, y, z};
            const std::size_t i = x * stride[0] + y * stride[1] + z * stride[2];
            if (c[axis] > 0) near[i] |= source[i - stride[axis]];
            if (c[axis] + 1 < dims[axis]) near[i] |= source[i + stride[axis]];
          }
        }
      }
    }
  }
  [[nodiscard]] std::size_t cell_of(const Eigen::Vector3f& p) const {
    const Eigen::Vector3i c = ((p - origin) / cell).array().floor().cast<int>();
    return (static_cast<std::size_t>(c.z()) * dims.y() + c.y()) * dims.x() + c.x();
  }
  // False only when no point lies within `cell` of p.
  [[nodiscard]] bool maybe_near(const Eigen::Vector3f& p) const {
    const Eigen::Vector3f g = (p - origin) / cell;
    if (!((g.array() >= 0).all() && (g.array() < dims.cast<float>().array()).all())) return false;
    return near[cell_of(p)] != 0;
  }
};

struct CloudIndex {
  pcl::PointCloud<pcl::PointXYZ>::Ptr points{new pcl::PointCloud<pcl::PointXYZ>};
  std::vector<int> instance;  // per kept point
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  Eigen::AlignedBox3f bounds;
  NearGrid grid;
};
void CloudIndexDeleter::operator()(CloudIndex* index) const {
  delete index;
}
}  // namespace detail

void CollisionWorld::set_cloud(const PointCloud& cloud, const std::vector<int>& ignore_instances) {
  if (!cloud.xyz.allFinite()) throw InputError("collision world: the scene cloud has non-finite points");
  std::unique_ptr<detail::CloudIndex, detail::CloudIndexDeleter> index(new detail::CloudIndex);
  const bool labelled = cloud.has_instance();
  index->points->reserve(static_cast<std::size_t>(cloud.size()));
  for (Eigen::Index i = 0; i < cloud.size(); ++i) {
    const int instance = labelled ? cloud.instance[i] : 0;
    if (std::find(ignore_instances.begin(), ignore_instances.end(), instance) != ignore_instances.end()) {
      continue;
    }
    const Eigen::Vector3f p = cloud.xyz.col(i);
    index->points->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    index->instance.push_back(instance);
    index->bounds.extend(p);
  }
  if (!index->points->empty()) {
    index->tree.setInputCloud(index->points);
    index->grid.build(*index->points, index->bounds);
  }
  impl_->cloud = std::move(index);
}

std::size_t CollisionWorld::cloud_size() const {
  return impl_->cloud ? impl_->cloud->points->size() : 0;
}

std::vector<bool> CollisionWorld::cloud_collides(const Eigen::Matrix3Xf& object_points,
                                                 const std::vector<Eigen::Isometry3d>& T_world_object,
                                                 const CloudQuery& query) const {
  if (!(query.tolerance >= 0) || !std::isfinite(query.tolerance)) {
    throw InputError("collision: the cloud tolerance must be a non-negative distance, got " +
                     std::to_string(query.tolerance));
  }
  if (!object_points.allFinite()) throw InputError("collision: the object points are not finite");
  std::vector<bool> out(T_world_object.size(), false);
  const detail::CloudIndex* index = impl_->cloud.get();
  if (index == nullptr || index->points->empty() || object_points.cols() == 0) return out;

  // Slightly wider than the tolerance (FLANN's radius is exclusive), then the exact inclusive test.
  const auto radius = static_cast<float>(query.tolerance * (1 + 1e-6) + 1e-9);
  const auto tolerance2 = static_cast<float>(query.tolerance * query.tolerance);
  const bool filter = !query.ignore_instances.empty();
  // A neighbour within the tolerance is then in an adjacent cell of the pre-filter.
  const bool prefilter = query.tolerance <= index->grid.cell;
  std::vector<int> found;
  std::vector<float> found2;
  for (std::size_t p = 0; p < T_world_object.size(); ++p) {
    const Eigen::Isometry3d& T = T_world_object[p];
    if (!T.matrix().allFinite()) throw InputError("collision: pose " + std::to_string(p) + " is not finite");
    const Eigen::Matrix3f R = T.linear().cast<float>();
    const Eigen::Vector3f t = T.translation().cast<float>();
    for (Eigen::Index i = 0; i < object_points.cols() && !out[p]; ++i) {
      const Eigen::Vector3f q = R * object_points.col(i) + t;
      if (prefilter && !index->grid.maybe_near(q)) continue;
      // Without per-query exclusions the nearest point decides; with them, every neighbour is looked at.
      const int n =
          index->tree.radiusSearch(pcl::PointXYZ(q.x(), q.y(), q.z()), radius, found, found2, filter ? 0 : 1);
      for (int k = 0; k < n; ++k) {
        if (found2[static_cast<std::size_t>(k)] > tolerance2) continue;
        const int instance = index->instance[static_cast<std::size_t>(found[static_cast<std::size_t>(k)])];
        if (filter && std::find(query.ignore_instances.begin(), query.ignore_instances.end(), instance) !=
                          query.ignore_instances.end()) {
          continue;
        }
        out[p] = true;
        break;
      }
    }
  }
  return out;
}

}  // namespace gopla::geometry
