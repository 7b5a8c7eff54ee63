#include "gopla/geometry/support.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include <pcl/ModelCoefficients.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>
#include <Eigen/Eigenvalues>

#include "gopla/kernel/error.hpp"

namespace gopla::geometry {
namespace {

struct Plane {
  Eigen::Vector3d normal;
  double offset = 0;
};

// Least-squares plane (smallest principal axis) of the points within
// `threshold` of `plane`; returns the refitted plane, or `plane` if too few.
Plane refit(const std::vector<Eigen::Vector3d>& points, const Plane& plane, double threshold, long& inliers,
            Eigen::Vector3d& centroid) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  long n = 0;
  for (const auto& p : points) {
    if (std::abs(plane.normal.dot(p) + plane.offset) <= threshold) {
      sum += p;
      ++n;
    }
  }
  inliers = n;
  if (n < 3) return plane;
  centroid = sum / static_cast<double>(n);
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& p : points) {
    if (std::abs(plane.normal.dot(p) + plane.offset) <= threshold) {
      const Eigen::Vector3d q = p - centroid;
      scatter += q * q.transpose();
    }
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
  Eigen::Vector3d normal = eig.eigenvectors().col(0);  // eigenvalues ascending
  if (normal.dot(plane.normal) < 0) normal = -normal;
  return {normal, -normal.dot(centroid)};
}

}  // namespace

SupportFrame support_frame_from_plane(const Eigen::Vector3d& normal_in, double offset_in,
                                      const std::optional<Eigen::Vector3d>& origin_near) {
  const double length = normal_in.norm();
  if (!(length > 1e-12) || !std::isfinite(length) || !std::isfinite(offset_in)) {
    throw InputError("support_frame_from_plane: the plane normal is zero or not finite");
  }
  Eigen::Vector3d z = normal_in / length;
  double offset = offset_in / length;
  if (offset < 0) {  // the camera (origin) must be on the side the normal points to
    z = -z;
    offset = -offset;
  }
  // y: the viewing direction on the plane; looking straight down, image up.
  Eigen::Vector3d y = Eigen::Vector3d::UnitZ() - z.z() * z;
  if (y.norm() < 1e-6) y = -Eigen::Vector3d::UnitY() - (-z.y()) * z;
  y.normalize();
  const Eigen::Vector3d x = y.cross(z);

  Eigen::Vector3d origin;
  if (origin_near) {
    origin = *origin_near - (z.dot(*origin_near) + offset) * z;
  } else if (z.z() < -1e-6) {  // the optical axis t·e_z meets the plane in front at t = -offset / z_z
    origin = Eigen::Vector3d(0, 0, -offset / z.z());
  } else {
    origin = -offset * z;
  }
  SupportFrame frame;
  frame.normal = z;
  frame.offset = offset;
  frame.T_camera_support.linear().col(0) = x;
  frame.T_camera_support.linear().col(1) = y;
  frame.T_camera_support.linear().col(2) = z;
  frame.T_camera_support.translation() = origin;
  return frame;
}

SupportFrame fit_support_plane(const PointCloud& cloud, const PlaneFitOptions& options) {
  std::vector<Eigen::Vector3d> points;
  points.reserve(static_cast<std::size_t>(cloud.size()));
  for (Eigen::Index i = 0; i < cloud.size(); ++i) {
    if (cloud.xyz.col(i).allFinite()) points.push_back(cloud.xyz.col(i).cast<double>());
  }
  if (points.empty()) throw InputError("fit_support_plane: the cloud has no (finite) points");
  if (points.size() < 3) throw InputError("fit_support_plane: a plane needs at least 3 points");

  // RANSAC on an even subset: the plane of 30k points is as good as of 300k, 10x sooner.
  const std::size_t step =
      std::max<std::size_t>(1, (points.size() + static_cast<std::size_t>(options.max_points) - 1) /
                                   static_cast<std::size_t>(std::max(1L, options.max_points)));
  pcl::PointCloud<pcl::PointXYZ>::Ptr subset(new pcl::PointCloud<pcl::PointXYZ>);
  subset->reserve(points.size() / step + 1);
  for (std::size_t i = 0; i < points.size(); i += step) {
    subset->push_back(pcl::PointXYZ(static_cast<float>(points[i].x()), static_cast<float>(points[i].y()),
                                    static_cast<float>(points[i].z())));
  }
  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setDistanceThreshold(options.distance_threshold);
  seg.setMaxIterations(options.max_iterations);
  seg.setOptimizeCoefficients(true);
  if (options.up) {
    seg.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
    seg.setAxis(options.up->normalized().cast<float>());
    seg.setEpsAngle(options.max_tilt_degrees * std::numbers::pi / 180.0);
  } else {
    seg.setModelType(pcl::SACMODEL_PLANE);
  }
  seg.setInputCloud(subset);
  pcl::PointIndices inlier_indices;
  pcl::ModelCoefficients coefficients;
  seg.segment(inlier_indices, coefficients);
  if (coefficients.values.size() != 4 || inlier_indices.indices.size() < 3) {
    throw InputError("fit_support_plane: no plane found in " + std::to_string(points.size()) + " points" +
                     (options.up
                          ? " within " + std::to_string(options.max_tilt_degrees) + "° of the up direction"
                          : std::string()));
  }
  Plane plane{Eigen::Vector3d(coefficients.values[0], coefficients.values[1], coefficients.values[2]),
              coefficients.values[3]};
  const double length = plane.normal.norm();
  plane.normal /= length;
  plane.offset /= length;

  long inliers = 0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  plane = refit(points, plane, options.distance_threshold, inliers, centroid);
  plane = refit(points, plane, options.distance_threshold, inliers, centroid);
  if (inliers < std::max(3L, options.min_inliers)) {
    throw InputError("fit_support_plane: no plane: the best one has " + std::to_string(inliers) + " of " +
                     std::to_string(points.size()) + " points within " +
                     std::to_string(options.distance_threshold) + " m (need " +
                     std::to_string(options.min_inliers) + ")");
  }
  SupportFrame frame = support_frame_from_plane(plane.normal, plane.offset, centroid);
  frame.inliers = inliers;
  return frame;
}

double height_above(const SupportFrame& support, const Eigen::Vector3d& p_camera) {
  return support.normal.dot(p_camera) + support.offset;
}

Eigen::Matrix3Xd to_support_frame(const SupportFrame& support, const Eigen::Matrix3Xf& p_camera) {
  // A plain loop: the expression form evaluated a double copy of the cloud
  // first (a second 7 MB temporary for an mOSD frame, and its page faults).
  const Eigen::Isometry3d T = support.T_camera_support.inverse();
  const Eigen::Matrix3d R = T.linear();
  const Eigen::Vector3d t = T.translation();
  Eigen::Matrix3Xd out(3, p_camera.cols());
  for (Eigen::Index i = 0; i < p_camera.cols(); ++i) out.col(i) = R * p_camera.col(i).cast<double>() + t;
  return out;
}

}  // namespace gopla::geometry
