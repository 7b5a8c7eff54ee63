// FCL mesh-mesh collision and distance on boxes with analytic answers, and
// the mesh-point-cloud test with its 1 cm tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "gopla/geometry/collision.hpp"
#include "gopla/kernel/error.hpp"
#include "volume_test_meshes.hpp"

namespace gopla::geometry {
namespace {

using test::box_mesh;

Eigen::Isometry3d at(double x, double y, double z, double yaw = 0) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() << x, y, z;
  return T;
}

// Scene: a 10 cm cube at the origin (instance 1). Object: 6 x 4 x 8 cm box.
class BoxCollisionTest : public ::testing::Test {
 protected:
  void SetUp() override { world.add_mesh(box_mesh({0.05f, 0.05f, 0.05f}), Eigen::Isometry3d::Identity(), 1); }
  CollisionWorld world;
  CollisionMesh object{box_mesh({0.03f, 0.02f, 0.04f})};
};

TEST_F(BoxCollisionTest, SeparatedOverlappingTouching) {
  const std::vector<Eigen::Isometry3d> poses = {at(0.10, 0, 0), at(0.075, 0, 0), at(0.0, 0.07, 0.0),
                                                at(0.08, 0, 0)};
  const std::vector<bool> hit = world.collides(object, poses);
  const std::vector<double> d = world.distances(object, poses);
  EXPECT_FALSE(hit[0]);
  EXPECT_NEAR(d[0], 0.02, 1e-6);  // face to face
  EXPECT_TRUE(hit[1]);            // 5 mm overlap
  EXPECT_EQ(d[1], 0.0);
  EXPECT_TRUE(hit[2]);  // 5 mm overlap along y
  EXPECT_EQ(d[2], 0.0);
  // Touching faces: distance zero; FCL counts the shared face as contact.
  EXPECT_NEAR(d[3], 0.0, 1e-9);
  EXPECT_TRUE(hit[3]);
}

TEST_F(BoxCollisionTest, RotatedEdgeToFaceDistance) {
  // Yawed 45 degrees, the object's vertical edge leads: half extent along x is (0.03 + 0.02) / sqrt(2).
  const double reach = 0.05 / std::sqrt(2.0);
  const std::vector<Eigen::Isometry3d> poses = {at(0.05 + reach + 0.01, 0, 0, M_PI / 4),
                                                at(0.05 + reach - 0.002, 0, 0, M_PI / 4)};
  const std::vector<double> d = world.distances(object, poses);
  EXPECT_NEAR(d[0], 0.01, 1e-6);
  EXPECT_EQ(d[1], 0.0);
  EXPECT_EQ(world.collides(object, poses), (std::vector<bool>{false, true}));
}

TEST_F(BoxCollisionTest, CornerToCornerDistance) {
  // Object corner (-0.03, -0.02, -0.04) offset by (0.01, 0.02, 0.02) from the cube's corner (0.05, 0.05,
  // 0.05).
  const Eigen::Isometry3d pose = at(0.05 + 0.03 + 0.01, 0.05 + 0.02 + 0.02, 0.05 + 0.04 + 0.02);
  EXPECT_NEAR(world.distances(object, {pose})[0], std::sqrt(0.01 * 0.01 + 0.02 * 0.02 + 0.02 * 0.02), 1e-6);
}

TEST_F(BoxCollisionTest, BatchAlongALine) {
  std::vector<Eigen::Isometry3d> poses;
  for (int n = 0; n <= 40; ++n) poses.push_back(at(0.0025 + 0.005 * n, 0.01, -0.02));
  const std::vector<bool> hit = world.collides(object, poses);
  const std::vector<double> d = world.distances(object, poses);
  for (int n = 0; n <= 40; ++n) {
    const double x = 0.0025 + 0.005 * n;
    EXPECT_EQ(hit[n], x < 0.08) << "x = " << x;
    EXPECT_NEAR(d[n], std::max(0.0, x - 0.08), 1e-6) << "x = " << x;
  }
}

TEST_F(BoxCollisionTest, ContainmentCountsAsCollision) {
  CollisionWorld big;
  big.add_mesh(box_mesh({0.2f, 0.2f, 0.2f}), at(0.1, 0, 0), 3);
  // Wholly inside: the surfaces never meet, FCL alone would say "free".
  EXPECT_TRUE(big.collides(object, {at(0.1, 0.01, 0.02)})[0]);
  EXPECT_EQ(big.distances(object, {at(0.1, 0.01, 0.02)})[0], 0.0);
  // And the other way round: the scene cube inside a large object.
  CollisionMesh huge(box_mesh({0.3f, 0.3f, 0.3f}));
  EXPECT_TRUE(world.collides(huge, {at(0.02, 0, 0)})[0]);
  EXPECT_FALSE(big.collides(object, {at(0.5, 0, 0)})[0]);
}

TEST_F(BoxCollisionTest, IgnoredInstancesAndNearestOfSeveral) {
  world.add_mesh(box_mesh({0.05f, 0.05f, 0.05f}), at(0.3, 0, 0), 2);
  MeshQuery ignore_first;
  ignore_first.ignore_instances = {1};
  const Eigen::Isometry3d pose = at(0.07, 0, 0);  // overlaps 1, 15 cm from 2
  EXPECT_TRUE(world.collides(object, {pose})[0]);
  EXPECT_FALSE(world.collides(object, {pose}, ignore_first)[0]);
  EXPECT_NEAR(world.distances(object, {pose}, ignore_first)[0], 0.3 - 0.05 - 0.07 - 0.03, 1e-6);
  EXPECT_NEAR(world.distances(object, {at(0.21, 0, 0)})[0], 0.3 - 0.05 - 0.21 - 0.03, 1e-6);
  MeshQuery ignore_all;
  ignore_all.ignore_instances = {1, 2};
  EXPECT_TRUE(std::isinf(world.distances(object, {pose}, ignore_all)[0]));
}

TEST(CollisionInput, RejectsBadMeshesAndPoses) {
  EXPECT_THROW(CollisionMesh{Mesh{}}, InputError);
  Mesh broken = box_mesh({0.01f, 0.01f, 0.01f});
  broken.faces(0, 0) = 8;
  EXPECT_THROW(CollisionMesh{broken}, InputError);
  CollisionWorld world;
  world.add_mesh(box_mesh({0.05f, 0.05f, 0.05f}), Eigen::Isometry3d::Identity(), 1);
  Eigen::Isometry3d nan = Eigen::Isometry3d::Identity();
  nan.translation().x() = std::nan("");
  const CollisionMesh object(box_mesh({0.01f, 0.01f, 0.01f}));
  EXPECT_THROW((void)world.collides(object, {nan}), InputError);
  EXPECT_THROW((void)world.distances(object, {nan}), InputError);
  EXPECT_THROW(world.add_mesh(object, nan, 2), InputError);
  PoseBatch poses;
  poses.poses.setZero(2, 3);
  Eigen::VectorXd heights(3);
  EXPECT_THROW((void)placement_poses(poses, Eigen::Isometry3d::Identity(), &heights), InputError);
}

TEST(PlacementPoses, YawAboutTheSupportNormalThenTheSupportPose) {
  PoseBatch poses;
  poses.poses.resize(1, 3);
  poses.poses << 0.2, -0.1, M_PI / 2;
  Eigen::VectorXd heights(1);
  heights << 0.05;
  const Eigen::Isometry3d T_world_support = at(1, 2, 3, 0.5);
  const Eigen::Isometry3d T = placement_poses(poses, T_world_support, &heights)[0];
  // The object's +x axis points along the support's +y.
  EXPECT_TRUE(
      (T.linear() * Eigen::Vector3d::UnitX()).isApprox(T_world_support.linear() * Eigen::Vector3d::UnitY()));
  EXPECT_TRUE(T.translation().isApprox(T_world_support * Eigen::Vector3d(0.2, -0.1, 0.05)));
}

// Scene cloud: a table (instance 1) at z = 0 sampled every 5 mm, and one point
// of another object (instance 2) at (0.2, 0, 0.05). The object: one point at
// its bottom (resting on the table) and one on its side at (0.03, 0, 0.05).
class CloudCollisionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const int n = 101;
    cloud.xyz.resize(3, n * n + 1);
    cloud.instance.resize(n * n + 1);
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        cloud.xyz.col(j * n + i) << -0.25f + 0.005f * i, -0.25f + 0.005f * j, 0.0f;
        cloud.instance[j * n + i] = 1;
      }
    }
    cloud.xyz.col(n * n) << 0.2f, 0.0f, 0.05f;
    cloud.instance[n * n] = 2;
    object.resize(3, 2);
    object << 0, 0.03f, 0, 0, 0, 0.05f;
  }
  // The object at x: its side point lies `gap` short of the other object's point.
  static Eigen::Isometry3d with_gap(double gap) { return at(0.2 - 0.03 - gap, 0, 0); }

  PointCloud cloud;
  Eigen::Matrix3Xf object;
};

TEST_F(CloudCollisionTest, ToleranceJustInsideAndJustOutside) {
  CollisionWorld world;
  world.set_cloud(cloud, {1});  // the support
  EXPECT_EQ(world.cloud_size(), 1u);
  const std::vector<bool> hit =
      world.cloud_collides(object, {with_gap(0.0099), with_gap(0.0101), with_gap(-0.003)});
  EXPECT_EQ(hit, (std::vector<bool>{true, false, true}));
  CloudQuery wide;
  wide.tolerance = 0.02;
  EXPECT_TRUE(world.cloud_collides(object, {with_gap(0.015)}, wide)[0]);
}

TEST_F(CloudCollisionTest, TheSupportCountsUnlessIgnored) {
  CollisionWorld world;
  world.set_cloud(cloud);
  EXPECT_EQ(world.cloud_size(), cloud.xyz.cols());
  EXPECT_TRUE(world.cloud_collides(object, {with_gap(0.05)})[0]);  // the bottom point rests on the table
  CloudQuery ignore_support;
  ignore_support.ignore_instances = {1};
  EXPECT_EQ(
      world.cloud_collides(object, {with_gap(0.05), with_gap(0.0099), with_gap(0.0101)}, ignore_support),
      (std::vector<bool>{false, true, false}));
  // Lifted 2 cm above the table the support no longer matters.
  EXPECT_FALSE(world.cloud_collides(object, {at(0.0, 0.0, 0.02)})[0]);
}

// Against brute force, with the support left out at set_cloud and per query,
// for tolerances below and above the pre-filter's cell.
TEST(CloudCollision, MatchesBruteForce) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> coordinate(-0.2f, 0.2f);
  PointCloud cloud;
  cloud.xyz.resize(3, 1500);
  cloud.instance.resize(1500);
  for (Eigen::Index i = 0; i < cloud.size(); ++i) {
    cloud.xyz.col(i) << coordinate(rng), coordinate(rng), 0.3f * coordinate(rng);
    cloud.instance[i] = static_cast<int>(i % 3);
  }
  Eigen::Matrix3Xf object(3, 5);
  for (Eigen::Index i = 0; i < object.cols(); ++i)
    object.col(i) << 0.1f * coordinate(rng), 0.1f * coordinate(rng), 0;
  std::vector<Eigen::Isometry3d> poses;
  for (int p = 0; p < 200; ++p) {  // half of them beyond the cloud
    poses.push_back(at(2 * coordinate(rng), coordinate(rng), 0.3 * coordinate(rng), 10 * coordinate(rng)));
  }
  for (const double tolerance : {0.004, 0.01, 0.025}) {
    const auto brute = [&](int ignored) {
      std::vector<bool> out;
      for (const Eigen::Isometry3d& T : poses) {
        bool hit = false;
        for (Eigen::Index i = 0; i < object.cols() && !hit; ++i) {
          const Eigen::Vector3f q = (T * object.col(i).cast<double>()).cast<float>();
          for (Eigen::Index k = 0; k < cloud.size() && !hit; ++k) {
            hit =
                cloud.instance[k] != ignored && (cloud.xyz.col(k) - q).squaredNorm() <= tolerance * tolerance;
          }
        }
        out.push_back(hit);
      }
      return out;
    };
    CloudQuery query;
    query.tolerance = tolerance;
    CollisionWorld all, without_support;
    all.set_cloud(cloud);
    without_support.set_cloud(cloud, {1});
    const std::vector<bool> expected_all = brute(-1), expected_without = brute(1);
    EXPECT_EQ(all.cloud_collides(object, poses, query), expected_all) << tolerance;
    EXPECT_EQ(without_support.cloud_collides(object, poses, query), expected_without) << tolerance;
    query.ignore_instances = {1};
    EXPECT_EQ(all.cloud_collides(object, poses, query), expected_without) << tolerance;
    const long hits = std::count(expected_all.begin(), expected_all.end(), true);
    EXPECT_GT(hits, 5);
    EXPECT_LT(hits, 195);
  }
}

TEST(CloudCollision, FarApartCloudStaysExact) {
  // 200 m across: the pre-filter grid coarsens, the answers must not change.
  PointCloud cloud;
  cloud.xyz.resize(3, 2);
  cloud.xyz << 0, 200, 0, 0, 0, 0;
  Eigen::Matrix3Xf object = Eigen::Matrix3Xf::Zero(3, 1);
  CollisionWorld world;
  world.set_cloud(cloud);
  EXPECT_EQ(
      world.cloud_collides(object, {at(200.0099, 0, 0), at(200.0101, 0, 0), at(0, 0.0099, 0), at(0, 0, 0.5)}),
      (std::vector<bool>{true, false, true, false}));
}

TEST_F(CloudCollisionTest, RejectsBadInput) {
  CollisionWorld world;
  PointCloud bad = cloud;
  bad.xyz(1, 5) = std::nanf("");
  EXPECT_THROW(world.set_cloud(bad), InputError);
  world.set_cloud(cloud);
  CloudQuery negative;
  negative.tolerance = -0.01;
  EXPECT_THROW((void)world.cloud_collides(object, {with_gap(0.05)}, negative), InputError);
  // No cloud at all: nothing to collide with.
  EXPECT_FALSE(CollisionWorld().cloud_collides(object, {with_gap(0.0)})[0]);
}

}  // namespace
}  // namespace gopla::geometry
