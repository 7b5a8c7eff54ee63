// Support plane (PCL RANSAC) and the support frame of DESIGN §6.
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "gopla/geometry/support.hpp"
#include "gopla/kernel/error.hpp"

namespace {

using gopla::PointCloud;
using gopla::SupportFrame;
using gopla::geometry::fit_support_plane;
using gopla::geometry::support_frame_from_plane;

double degrees_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180 / std::numbers::pi;
}

// Points of the plane n·p + d = 0 (n unit) in a 1.2 m square around the point
// where the optical axis meets it, with Gaussian noise along the normal, plus
// `clutter` points in boxes up to 30 cm above it.
PointCloud noisy_plane(const Eigen::Vector3d& n, double d, double sigma, int count, int clutter,
                       unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0, sigma);
  std::uniform_real_distribution<double> u(-0.6, 0.6), h(0.02, 0.3);
  const Eigen::Vector3d centre(0, 0, -d / n.z());
  const Eigen::Vector3d a = n.unitOrthogonal(), b = n.cross(a);
  PointCloud cloud;
  cloud.xyz.resize(3, count + clutter);
  for (int i = 0; i < count; ++i)
    cloud.xyz.col(i) = (centre + u(rng) * a + u(rng) * b + noise(rng) * n).cast<float>();
  for (int i = 0; i < clutter; ++i) {
    const double s = 0.1 * (i % 5);  // five boxes side by side
    cloud.xyz.col(count + i) =
        (centre + (s + 0.05 * u(rng)) * a + 0.05 * u(rng) * b + h(rng) * n).cast<float>();
  }
  return cloud;
}

void expect_support_axes(const SupportFrame& f) {
  const Eigen::Matrix3d R = f.T_camera_support.linear();
  EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-9) << "orthonormal";
  EXPECT_NEAR(R.determinant(), 1.0, 1e-9) << "right-handed";
  EXPECT_LT((R.col(2) - f.normal).norm(), 1e-12) << "z is the normal";
  EXPECT_GT(f.offset, 0) << "the camera is on the normal's side";
  EXPECT_NEAR(f.normal.dot(f.T_camera_support.translation()) + f.offset, 0, 1e-9) << "origin on the plane";
  EXPECT_NEAR(R.col(0).dot(R.col(1).cross(R.col(2))), 1.0, 1e-9) << "x = y × z";
}

TEST(SupportFrame, AxesForACameraLookingDownAtATable) {
  // Camera 0.6 m above a table, pitched down 37° (like the mOSD frames).
  const double pitch = 37 * std::numbers::pi / 180;
  const Eigen::Vector3d n(0, -std::cos(pitch), -std::sin(pitch));
  const SupportFrame f = support_frame_from_plane(n, 0.6);
  expect_support_axes(f);
  const Eigen::Matrix3d R = f.T_camera_support.linear();
  EXPECT_GT(R.col(0).x(), 0.99) << "x points to the viewer's right (camera +x)";
  EXPECT_GT(R.col(1).z(), 0.5) << "y points away from the viewer";
  EXPECT_NEAR(R.col(1).x(), 0, 1e-12);
  EXPECT_NEAR(f.T_camera_support.translation().x(), 0, 1e-12) << "origin on the optical axis";
  EXPECT_NEAR(f.T_camera_support.translation().y(), 0, 1e-12);
  EXPECT_NEAR(f.T_camera_support.translation().z(), 0.6 / std::sin(pitch), 1e-9);
  // Table points to the camera's right and farther away have support x > 0 and y > 0.
  const Eigen::Vector3d right = f.T_camera_support.translation() + Eigen::Vector3d(0.3, 0, 0);
  const Eigen::Vector3d farther = f.T_camera_support.translation() * 1.2;  // along the viewing ray
  const Eigen::Isometry3d T_support_camera = f.T_camera_support.inverse();
  EXPECT_NEAR((T_support_camera * right).x(), 0.3, 1e-9);
  EXPECT_NEAR((T_support_camera * right).z(), 0, 1e-9);
  EXPECT_GT((T_support_camera * farther).y(), 0.1);
  EXPECT_NEAR((T_support_camera * farther).x(), 0, 1e-9);
}

TEST(SupportFrame, FlipsTheNormalTowardsTheCameraAndNormalizes) {
  const SupportFrame f = support_frame_from_plane(Eigen::Vector3d(0, 2, 1), -1.5);  // points away: flipped
  expect_support_axes(f);
  EXPECT_LT((f.normal - Eigen::Vector3d(0, -2, -1).normalized()).norm(), 1e-12);
  EXPECT_NEAR(f.offset, 1.5 / std::sqrt(5.0), 1e-12);
  EXPECT_GT(f.T_camera_support.linear().col(0).x(), 0.99);
}

TEST(SupportFrame, CameraLookingStraightDownUsesImageUpAsAway) {
  const SupportFrame f = support_frame_from_plane(Eigen::Vector3d(0, 0, -1), 1.0);
  expect_support_axes(f);
  const Eigen::Matrix3d R = f.T_camera_support.linear();
  EXPECT_LT((R.col(0) - Eigen::Vector3d::UnitX()).norm(), 1e-12) << "x right";
  EXPECT_LT((R.col(1) + Eigen::Vector3d::UnitY()).norm(), 1e-12) << "y = image up";
  EXPECT_LT((f.T_camera_support.translation() - Eigen::Vector3d(0, 0, 1)).norm(), 1e-12);
}

TEST(SupportFrame, OriginNearAGivenPointAndAxisMissingThePlane) {
  // A plane the optical axis never meets (the camera looks along it, above it).
  const SupportFrame f = support_frame_from_plane(Eigen::Vector3d(0, -1, 0), 0.5);
  expect_support_axes(f);
  EXPECT_LT((f.T_camera_support.translation() - Eigen::Vector3d(0, 0.5, 0)).norm(), 1e-12)
      << "foot of the perpendicular";
  const SupportFrame g =
      support_frame_from_plane(Eigen::Vector3d(0, -1, 0), 0.5, Eigen::Vector3d(0.2, 0.1, 2.0));
  EXPECT_LT((g.T_camera_support.translation() - Eigen::Vector3d(0.2, 0.5, 2.0)).norm(), 1e-12)
      << "projection";
  EXPECT_THROW((void)support_frame_from_plane(Eigen::Vector3d::Zero(), 1.0), gopla::InputError);
}

TEST(FitSupportPlane, NoisySyntheticPlaneWithClutter) {
  for (unsigned seed : {1U, 2U, 3U}) {
    const Eigen::Vector3d n = Eigen::Vector3d(0.15 * seed, -0.8, -0.55).normalized();
    const double d = 0.7;
    const PointCloud cloud = noisy_plane(n, d, 0.003, 40000, 8000, seed);
    const SupportFrame f = fit_support_plane(cloud);
    EXPECT_LT(degrees_between(f.normal, n), 1.0) << "seed " << seed;
    EXPECT_NEAR(f.offset, d, 0.005);
    EXPECT_GT(f.inliers, 38000);
    EXPECT_LT(f.inliers, 40000 + 1000);
    expect_support_axes(f);
    EXPECT_NEAR(gopla::geometry::height_above(f, Eigen::Vector3d::Zero()), d, 0.005) << "camera height";
  }
}

TEST(FitSupportPlane, UpDirectionPrefersTheFloorOverALargerWall) {
  // A wall facing the camera (60k points) and a floor below it (30k points).
  PointCloud wall = noisy_plane(Eigen::Vector3d(0, 0, -1), 2.0, 0.002, 60000, 0, 4);
  PointCloud floor = noisy_plane(Eigen::Vector3d(0, -1, -0.2).normalized(), 0.8, 0.002, 30000, 0, 5);
  PointCloud both;
  both.xyz.resize(3, wall.size() + floor.size());
  both.xyz << wall.xyz, floor.xyz;
  EXPECT_LT(degrees_between(fit_support_plane(both).normal, Eigen::Vector3d(0, 0, -1)), 2.0)
      << "largest plane";
  gopla::geometry::PlaneFitOptions options;
  options.up = Eigen::Vector3d(0, -1, 0);
  EXPECT_LT(
      degrees_between(fit_support_plane(both, options).normal, Eigen::Vector3d(0, -1, -0.2).normalized()),
      1.0);
}

TEST(FitSupportPlane, RejectsEmptyCloudsAndPlanelessClouds) {
  EXPECT_THROW((void)fit_support_plane(PointCloud{}), gopla::InputError);
  PointCloud nan;
  nan.xyz = Eigen::Matrix3Xf::Constant(3, 500, std::numeric_limits<float>::quiet_NaN());
  EXPECT_THROW((void)fit_support_plane(nan), gopla::InputError);
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(-1, 1);
  PointCloud scatter;
  scatter.xyz.resize(3, 2000);
  for (int i = 0; i < 2000; ++i) scatter.xyz.col(i) << u(rng), u(rng), 2 + u(rng);
  gopla::geometry::PlaneFitOptions options;
  options.min_inliers = 500;
  EXPECT_THROW((void)fit_support_plane(scatter, options), gopla::InputError);
}

}  // namespace
