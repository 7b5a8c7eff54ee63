// The collision guidance cost (paper eq. 4) of pose batches and its gradient
// with respect to (x, y, yaw) on the support, against finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "gopla/geometry/tsdf.hpp"
#include "gopla/kernel/error.hpp"
#include "volume_test_meshes.hpp"

namespace gopla::geometry {
namespace {

// Area-uniform samples on the surface of a box resting on z = 0, centred in x and y.
Eigen::Matrix3Xf box_surface_points(const Eigen::Vector3f& half, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(-1, 1);
  const Eigen::Vector3f area(half.y() * half.z(), half.x() * half.z(), half.x() * half.y());
  std::discrete_distribution<int> axis({area.x(), area.y(), area.z()});
  Eigen::Matrix3Xf points(3, count);
  for (int i = 0; i < count; ++i) {
    const int a = axis(rng);
    Eigen::Vector3f p(unit(rng) * half.x(), unit(rng) * half.y(), unit(rng) * half.z());
    p[a] = (unit(rng) < 0 ? -1.0f : 1.0f) * half[a];
    p.z() += half.z();
    points.col(i) = p;
  }
  return points;
}

Eigen::Isometry3d planar(double x, double y, double z, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() << x, y, z;
  return T;
}

// An obstacle box on the support, seen through a volume frame that is rotated
// and shifted relative to the support frame (as a camera-frame volume would be).
class CollisionCostTest : public ::testing::Test {
 protected:
  void SetUp() override {
    T_volume_support.linear() =
        Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.3, -0.2, 1).normalized()).toRotationMatrix();
    T_volume_support.translation() << 0.1, -0.05, 0.2;
    const Eigen::Isometry3d T_support_obstacle = planar(0.1, 0.05, 0.04, 0.3);
    Eigen::AlignedBox3f region;
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d corner((c & 1) ? 0.3 : -0.2, (c & 2) ? 0.3 : -0.2, (c & 4) ? 0.15 : -0.05);
      region.extend((T_volume_support * corner).cast<float>());
    }
    volume = std::make_unique<TsdfVolume>(TsdfVolume::from_meshes(
        TsdfGrid::covering(region, 0.005f, 0.02f), {test::box_mesh({0.04f, 0.03f, 0.04f})},
        {(T_volume_support * T_support_obstacle).cast<float>()}));
    object = box_surface_points({0.08f, 0.015f, 0.02f}, 512, 5);
    options.T_volume_support = T_volume_support;
  }

  double cost_of(double x, double y, double yaw, const CollisionCostOptions& o) const {
    PoseBatch one;
    one.poses.resize(1, 3);
    one.poses << x, y, yaw;
    return collision_cost(*volume, one, object, nullptr, o).cost[0];
  }

  Eigen::Isometry3d T_volume_support = Eigen::Isometry3d::Identity();
  std::unique_ptr<TsdfVolume> volume;
  Eigen::Matrix3Xf object;
  CollisionCostOptions options;
};

TEST_F(CollisionCostTest, MarginZeroIsEquationFour) {
  PoseBatch poses;
  poses.poses.resize(2, 3);
  poses.poses << 0.03, 0.06, 0.4,  //
      -0.15, -0.15, 0.0;           // far from the obstacle
  const CollisionCost result = collision_cost(*volume, poses, object, nullptr, options);
  // sum_i -min(TSDF(T O_i), 0), straight from query().
  const Eigen::Isometry3f T = (T_volume_support * planar(0.03, 0.06, 0, 0.4)).cast<float>();
  Eigen::VectorXf values;
  volume->query(T * object, values);
  EXPECT_NEAR(result.cost[0], -values.cwiseMin(0.0f).cast<double>().sum(), 1e-5);
  EXPECT_GT(result.cost[0], 0.05);
  EXPECT_GT(result.penetrating[0], 20);
  EXPECT_EQ(result.cost[1], 0.0);
  EXPECT_EQ(result.gradient.row(1), Eigen::RowVector3d::Zero());
}

TEST_F(CollisionCostTest, GradientMatchesFiniteDifferences) {
  PoseBatch poses;
  poses.poses.resize(5, 3);
  poses.poses << 0.03, 0.06, 0.4,  //
      0.16, 0.0, -0.8,             //
      0.1, 0.12, 1.2,              //
      0.05, 0.05, 2.5,             //
      0.18, 0.09, -2.0;
  for (const float margin : {0.0f, 0.01f}) {
    CollisionCostOptions o = options;
    o.margin = margin;
    const CollisionCost result = collision_cost(*volume, poses, object, nullptr, o);
    for (Eigen::Index p = 0; p < poses.size(); ++p) {
      const double x = poses.poses(p, 0), y = poses.poses(p, 1), yaw = poses.poses(p, 2);
      const double h = 1e-4, h_yaw = 1e-3;
      const Eigen::Vector3d fd((cost_of(x + h, y, yaw, o) - cost_of(x - h, y, yaw, o)) / (2 * h),
                               (cost_of(x, y + h, yaw, o) - cost_of(x, y - h, yaw, o)) / (2 * h),
                               (cost_of(x, y, yaw + h_yaw, o) - cost_of(x, y, yaw - h_yaw, o)) / (2 * h_yaw));
      const Eigen::Vector3d analytic = result.gradient.row(p).transpose();
      ASSERT_GT(result.cost[p], 0.01) << "pose " << p << " should overlap the obstacle";
      const double planar_scale = fd.head<2>().norm();
      EXPECT_NEAR(analytic.x(), fd.x(), 0.05 * planar_scale + 0.05) << "pose " << p << " margin " << margin;
      EXPECT_NEAR(analytic.y(), fd.y(), 0.05 * planar_scale + 0.05) << "pose " << p << " margin " << margin;
      EXPECT_NEAR(analytic.z(), fd.z(), 0.05 * std::abs(fd.z()) + 0.01)
          << "pose " << p << " margin " << margin;
      // A small step against the gradient lowers the cost (the guidance pushes out of collision).
      const Eigen::Vector3d step = -1e-3 * analytic.normalized();
      EXPECT_LT(cost_of(x + step.x(), y + step.y(), yaw + step.z(), o), result.cost[p]);
    }
  }
}

TEST_F(CollisionCostTest, YawGradientIsTheRotationAboutTheSupportNormal) {
  PoseBatch poses;
  poses.poses.resize(1, 3);
  poses.poses << 0.16, 0.0, -0.8;
  Eigen::VectorXd heights(1);
  heights << 0.01;
  const CollisionCost planar_cost = collision_cost(*volume, poses, object, &heights, options);
  const Eigen::Isometry3f T = (T_volume_support * planar(0.16, 0.0, 0.01, -0.8)).cast<float>();
  const CollisionCostSE3 full = collision_cost(*volume, {T}, object);
  EXPECT_NEAR(planar_cost.cost[0], full.cost[0], 1e-5 * full.cost[0]);
  const Eigen::Vector3d z_volume = T_volume_support.linear().col(2);
  EXPECT_NEAR(planar_cost.gradient(0, 2), full.gradient.row(0).tail<3>().dot(z_volume.transpose()), 1e-4);
  EXPECT_NEAR(planar_cost.gradient(0, 0),
              full.gradient.row(0).head<3>().dot(T_volume_support.linear().col(0)), 1e-4);
}

TEST_F(CollisionCostTest, SE3GradientMatchesFiniteDifferences) {
  const Eigen::Isometry3f T =
      (T_volume_support * planar(0.05, 0.02, 0.015, 0.9) * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()))
          .cast<float>();
  const CollisionCostSE3 result = collision_cost(*volume, {T}, object, 0.005f);
  ASSERT_GT(result.cost[0], 0.01);
  for (int a = 0; a < 6; ++a) {
    const float h = a < 3 ? 1e-4f : 1e-3f;
    Eigen::Isometry3f plus = T, minus = T;
    if (a < 3) {
      plus.translation()[a] += h;
      minus.translation()[a] -= h;
    } else {
      const Eigen::Vector3f axis = Eigen::Vector3f::Unit(a - 3);
      plus.linear() = Eigen::AngleAxisf(h, axis).toRotationMatrix() * T.linear();
      minus.linear() = Eigen::AngleAxisf(-h, axis).toRotationMatrix() * T.linear();
    }
    const double fd = (collision_cost(*volume, {plus}, object, 0.005f).cost[0] -
                       collision_cost(*volume, {minus}, object, 0.005f).cost[0]) /
                      (2.0 * h);
    EXPECT_NEAR(result.gradient(0, a), fd, 0.05 * std::abs(fd) + 0.05) << "component " << a;
  }
}

TEST_F(CollisionCostTest, MarginPenalisesNearMisses) {
  // The object's +x end 5 mm short of the obstacle's -x face (both unrotated).
  Eigen::Isometry3d T_support_obstacle = planar(0.1, 0.05, 0.04, 0.0);
  volume = std::make_unique<TsdfVolume>(
      TsdfVolume::from_meshes(volume->grid(), {test::box_mesh({0.04f, 0.03f, 0.04f})},
                              {(T_volume_support * T_support_obstacle).cast<float>()}));
  const double x = 0.1 - 0.04 - 0.005 - 0.08;
  CollisionCostOptions with_margin = options;
  with_margin.margin = 0.01f;
  EXPECT_EQ(cost_of(x, 0.05, 0.0, options), 0.0);
  EXPECT_GT(cost_of(x, 0.05, 0.0, with_margin), 0.0);
}

TEST_F(CollisionCostTest, RejectsMismatchedHeights) {
  PoseBatch poses;
  poses.poses.setZero(3, 3);
  Eigen::VectorXd heights(2);
  heights.setZero();
  EXPECT_THROW((void)collision_cost(*volume, poses, object, &heights, options), InputError);
}

}  // namespace
}  // namespace gopla::geometry
