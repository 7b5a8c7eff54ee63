#include "gopla/geometry/shape_descriptor.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <pcl/features/normal_3d.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_types.h>
#include <pcl/search/octree.h>
#include <Eigen/Eigenvalues>

#include "gopla/geometry/footprint.hpp"
#include "gopla/geometry/oriented_box.hpp"
#include "gopla/geometry/quantile.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::geometry {

namespace {

constexpr int kBins = 5;

double range_of(const std::vector<double>& v) {
  return quantile(v, 0.98) - quantile(v, 0.02);
}

int bin_of(double value, double lo, double hi, int bins) {
  const double t = (value - lo) / std::max(hi - lo, 1e-9);
  return std::clamp(static_cast<int>(t * bins), 0, bins - 1);
}

double polygon_area(const std::vector<Eigen::Vector2d>& polygon) {
  double twice = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
    twice += a.x() * b.y() - a.y() * b.x();
  }
  return std::abs(twice) / 2;
}

pcl::PointCloud<pcl::PointXYZ>::Ptr thinned(const Eigen::Matrix3Xf& points, double voxel) {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->reserve(static_cast<std::size_t>(points.cols()));
  for (Eigen::Index i = 0; i < points.cols(); ++i)
    cloud->emplace_back(points(0, i), points(1, i), points(2, i));
  if (voxel <= 0) return cloud;
  auto out = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setInputCloud(cloud);
  const auto leaf = static_cast<float>(voxel);
  grid.setLeafSize(leaf, leaf, leaf);
  grid.filter(*out);
  return out->size() >= 10 ? out : cloud;  // a tiny object keeps every point
}

}  // namespace

std::vector<float> shape_descriptor(const Eigen::Matrix3Xf& support_points,
                                    const ShapeDescriptorOptions& options) {
  if (support_points.cols() < 10)
    throw InputError("shape_descriptor: " + std::to_string(support_points.cols()) +
                     " points, at least 10 are needed");
  if (!support_points.allFinite()) throw InputError("shape_descriptor: a point is not finite");
  const pcl::PointCloud<pcl::PointXYZ>::Ptr cloud = thinned(support_points, options.voxel);
  const auto n = static_cast<Eigen::Index>(cloud->size());
  Eigen::Matrix3Xd p(3, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& q = (*cloud)[static_cast<std::size_t>(i)];
    p.col(i) = Eigen::Vector3d(q.x, q.y, q.z);
  }
  std::vector<float> out(kShapeDescriptorSize, 0.0F);
  auto set = [&](int k, double v) { out[static_cast<std::size_t>(k)] = static_cast<float>(v); };

  // Principal extents.
  const Eigen::Vector3d mean = p.rowwise().mean();
  const Eigen::Matrix3Xd centred = p.colwise() - mean;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pca(centred * centred.transpose() /
                                                           static_cast<double>(n));
  std::array<double, 3> extent{};
  for (int a = 0; a < 3; ++a) {
    const Eigen::Vector3d axis = pca.eigenvectors().col(a);
    std::vector<double> along(static_cast<std::size_t>(n));
    for (Eigen::Index i = 0; i < n; ++i) along[static_cast<std::size_t>(i)] = axis.dot(centred.col(i));
    extent[static_cast<std::size_t>(a)] = range_of(along);
  }
  std::sort(extent.begin(), extent.end(), std::greater<>());
  for (int a = 0; a < 3; ++a) set(a, extent[static_cast<std::size_t>(a)]);
  set(9, std::abs(pca.eigenvectors().col(2).z()));  // eigenvalues ascend: column 2 is the longest axis

  // Footprint and heights.
  std::vector<Eigen::Vector2d> xy(static_cast<std::size_t>(n));
  std::vector<double> z(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    xy[static_cast<std::size_t>(i)] = p.col(i).head<2>();
    z[static_cast<std::size_t>(i)] = p(2, i);
  }
  const OrientedRect rect = min_area_rect(xy);
  set(3, rect.size.x());
  set(4, rect.size.y());
  const double z_lo = quantile(z, 0.02), z_hi = quantile(z, 0.98);
  set(5, z_hi - z_lo);
  set(6, z_lo);
  set(7, z_hi);
  const double rect_area = rect.size.x() * rect.size.y();
  set(8, rect_area > 0 ? std::min(1.0, polygon_area(convex_hull(xy)) / rect_area) : 1.0);

  // Normals and surface variation (PCL's curvature: λ0 / (λ0 + λ1 + λ2)).
  // Normals of at most max_normals points, spread evenly over the thinned
  // cloud (each from its neighbours in all of it): the histograms' shares
  // hardly move, and a large object costs what a small one does.
  const auto step = static_cast<std::size_t>(
      std::max<Eigen::Index>(1, (n + options.max_normals - 1) / std::max(1, options.max_normals)));
  auto sampled = std::make_shared<pcl::Indices>();
  for (std::size_t i = 0; i < static_cast<std::size_t>(n); i += step) sampled->push_back(static_cast<int>(i));
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
  estimation.setInputCloud(cloud);
  estimation.setIndices(sampled);
  // An octree, not FLANN's k-d tree: PCL 1.13's FLANN radius search opens an
  // OpenMP region per query point, which took the training set's 30 k
  // objects minutes of mostly system time.
  estimation.setSearchMethod(std::make_shared<pcl::search::Octree<pcl::PointXYZ>>(options.normal_radius));
  estimation.setRadiusSearch(options.normal_radius);
  pcl::PointCloud<pcl::Normal> normals;
  estimation.compute(normals);
  int with_normal = 0, sides = 0, flat_top = 0;
  std::array<double, kBins> up{}, variation{}, azimuth{};
  const double fold = std::numbers::pi / 2;
  for (std::size_t k = 0; k < sampled->size(); ++k) {
    const pcl::Normal& m = normals[k];
    const auto i = static_cast<Eigen::Index>((*sampled)[k]);
    if (!std::isfinite(m.normal_z) || !std::isfinite(m.curvature)) continue;
    ++with_normal;
    const double nz = std::abs(m.normal_z);
    up[static_cast<std::size_t>(bin_of(nz, 0, 1, kBins))] += 1;
    variation[static_cast<std::size_t>(bin_of(m.curvature, 0, 1.0 / 3.0, kBins))] += 1;
    if (nz > 0.9 && p(2, i) >= z_hi - 0.01) ++flat_top;
    if (nz < 0.5) {
      // Bins centred on the rectangle's axes (shifted by half a bin), so that a
      // box face's normals do not straddle a bin edge.
      double a = std::atan2(m.normal_y, m.normal_x) - rect.yaw + fold / 8;
      a = std::fmod(a, fold);
      if (a < 0) a += fold;
      azimuth[static_cast<std::size_t>(bin_of(a, 0, fold, 4))] += 1;
      ++sides;
    }
  }
  for (int b = 0; b < kBins; ++b) {
    set(10 + b, with_normal > 0 ? up[static_cast<std::size_t>(b)] / with_normal : 0.0);
    set(15 + b, with_normal > 0 ? variation[static_cast<std::size_t>(b)] / with_normal : 0.0);
  }
  // A box's faces fall in the bin of the rectangle's own axes, wherever the
  // fold puts them: rotate the histogram so that its fullest bin comes first.
  const auto fullest = std::max_element(azimuth.begin(), azimuth.begin() + 4) - azimuth.begin();
  for (int b = 0; b < 4; ++b)
    set(30 + b, sides > 0 ? azimuth[static_cast<std::size_t>((fullest + b) % 4)] / sides : 0.25);
  set(34, with_normal > 0 ? static_cast<double>(flat_top) / with_normal : 0.0);

  // Height profile: points and footprint radius per band.
  std::array<double, kBins> share{};
  std::array<std::vector<double>, kBins> radius;
  for (Eigen::Index i = 0; i < n; ++i) {
    const int b = bin_of(p(2, i), z_lo, z_hi, kBins);
    share[static_cast<std::size_t>(b)] += 1;
    radius[static_cast<std::size_t>(b)].push_back((p.col(i).head<2>() - rect.center).norm());
  }
  std::array<double, kBins> r{};
  double widest = 0;
  for (int b = 0; b < kBins; ++b) {
    const auto& v = radius[static_cast<std::size_t>(b)];
    r[static_cast<std::size_t>(b)] = v.empty() ? 0.0 : quantile(v, 0.95);
    widest = std::max(widest, r[static_cast<std::size_t>(b)]);
  }
  for (int b = 0; b < kBins; ++b) {
    set(20 + b, share[static_cast<std::size_t>(b)] / static_cast<double>(n));
    set(25 + b, widest > 0 ? r[static_cast<std::size_t>(b)] / widest : 0.0);
  }
  return out;
}

}  // namespace gopla::geometry
