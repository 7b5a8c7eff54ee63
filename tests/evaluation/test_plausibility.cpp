// The PP judges of docs/benchmark.md: exact meshes (touching is fine, a
// millimetre of overlap is not, the receptacle of `on` is allowed), the real
// cloud (any non-table point within 1 cm, labelled or not), and standing
// over the support.
#include <gtest/gtest.h>

#include "gopla/evaluation/plausibility.hpp"
#include "gopla/geometry/procedural.hpp"

namespace gopla::evaluation {
namespace {

// A box resting on z = 0, centred in x and y (object frame convention).
Mesh resting_box(const Eigen::Vector3f& size) {
  Mesh m = geometry::make_box_mesh(size);
  for (Eigen::Index i = 0; i < m.vertices.cols(); ++i) m.vertices(2, i) += size.z() / 2;
  return m;
}

Eigen::Isometry3d at(double x, double y, double z = 0) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

const std::vector<Eigen::Vector2d> kTable{{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};

MeshJudge judge_with_block() {
  // A 10 cm block (id 3) at the origin.
  return MeshJudge({SceneMesh{3, resting_box({0.1f, 0.1f, 0.1f}), at(0, 0)}}, kTable);
}

TEST(MeshPlausibility, TouchingIsNoCollisionButAMillimetreOfOverlapIs) {
  const MeshJudge judge = judge_with_block();
  const Mesh object = resting_box({0.04f, 0.04f, 0.04f});
  // Face to face: the block's face at x = 0.05, the object's at centre − 0.02.
  const PlausibilityCheck touching = judge.check(object, at(0.07, 0));
  EXPECT_TRUE(touching.plausible) << touching.why;
  const PlausibilityCheck overlap = judge.check(object, at(0.069, 0));
  EXPECT_FALSE(overlap.plausible);
  EXPECT_EQ(overlap.why, "collision");
  EXPECT_EQ(overlap.colliding, std::vector<int>{3});
  EXPECT_TRUE(judge.check(object, at(0.2, 0)).plausible);
}

TEST(MeshPlausibility, AnObjectWhollyInsideAnotherCollides) {
  const MeshJudge judge = judge_with_block();
  EXPECT_FALSE(judge.check(resting_box({0.02f, 0.02f, 0.02f}), at(0, 0, 0.02)).plausible);
}

TEST(MeshPlausibility, TheReceptacleOfOnMayBeTouched) {
  const MeshJudge judge = judge_with_block();
  const Mesh object = resting_box({0.04f, 0.04f, 0.04f});
  // Sunk 1 mm into the block's top: a collision unless the block is the receptacle.
  EXPECT_FALSE(judge.check(object, at(0, 0, 0.099)).plausible);
  EXPECT_TRUE(judge.check(object, at(0, 0, 0.099), {3}).plausible);
  EXPECT_TRUE(judge.check(object, at(0, 0, 0.1)).plausible);  // resting on its top
}

TEST(MeshPlausibility, AnObjectOffTheSupportIsImplausible) {
  const MeshJudge judge = judge_with_block();
  const PlausibilityCheck off = judge.check(resting_box({0.04f, 0.04f, 0.04f}), at(0.6, 0));
  EXPECT_FALSE(off.plausible);
  EXPECT_FALSE(off.supported);
  EXPECT_EQ(off.why, "off_support");
}

TEST(MeshPlausibility, ShrinkingMovesEveryFaceInward) {
  const Mesh box = resting_box({0.1f, 0.1f, 0.1f});
  const Mesh shrunk = shrunk_mesh(box, 0.001);
  const Eigen::AlignedBox3f b = shrunk.bounds();
  EXPECT_LT(b.max().x(), 0.05f);
  EXPECT_GT(b.max().x(), 0.049f);
  EXPECT_GT(b.min().z(), 0.0f);
}

// A cloud: a table patch (instance 1) and an unlabelled column of points (instance 0) at x = 0.2.
PointCloud real_like_cloud() {
  PointCloud cloud;
  std::vector<Eigen::Vector3f> pts;
  std::vector<int> ids;
  for (int i = -20; i <= 20; ++i)
    for (int j = -20; j <= 20; ++j) {
      pts.emplace_back(0.02f * float(i), 0.02f * float(j), 0.0f);
      ids.push_back(1);
    }
  for (int k = 0; k < 20; ++k) {
    pts.emplace_back(0.2f, 0.0f, 0.005f * float(k));
    ids.push_back(0);
  }
  cloud.xyz.resize(3, Eigen::Index(pts.size()));
  cloud.instance.resize(Eigen::Index(pts.size()));
  for (std::size_t i = 0; i < pts.size(); ++i) {
    cloud.xyz.col(Eigen::Index(i)) = pts[i];
    cloud.instance(Eigen::Index(i)) = ids[i];
  }
  return cloud;
}

TEST(CloudPlausibility, AnUnlabelledPointWithinOneCentimetreCollidesAndTheTableDoesNot) {
  const CloudJudge judge(real_like_cloud(), 1, kTable);
  const Mesh object = resting_box({0.06f, 0.06f, 0.06f});
  // On the table, far from the column: fine even though it rests on table points.
  EXPECT_TRUE(judge.check(object, at(-0.1, 0)).plausible);
  // Its face 5 mm from the column (x = 0.2): within 1 cm.
  const PlausibilityCheck near = judge.check(object, at(0.2 - 0.03 - 0.005, 0));
  EXPECT_FALSE(near.plausible);
  EXPECT_EQ(near.colliding, std::vector<int>{0});
  // 15 mm away: clear.
  EXPECT_TRUE(judge.check(object, at(0.2 - 0.03 - 0.015, 0)).plausible);
}

}  // namespace
}  // namespace gopla::evaluation
