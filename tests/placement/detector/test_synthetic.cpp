// Both detectors on a rendered tabletop whose answers are known exactly:
// positions, sizes and yaws in the support frame, colours, image boxes.
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <map>
#include <numbers>

#include <gtest/gtest.h>

#include "detector_fixture.hpp"
#include "synthetic_scene.hpp"

namespace gopla::test {
namespace {

class SyntheticScene : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ =
        std::filesystem::temp_directory_path() / ("gopla-detector-synthetic-" + std::to_string(::getpid()));
    write_synthetic_scene(dir_, known_objects());
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir_); }

  // The known world point in the detections' support frame.
  static Eigen::Vector3d in_support(const Detections& d, const Eigen::Vector3d& p_world) {
    const Eigen::Isometry3d T_support_world =
        d.scene->support.T_camera_support.inverse() * synthetic_camera_pose().inverse();
    return T_support_world * p_world;
  }
  static double yaw_in_support(const Detections& d, double yaw_world) {
    const Eigen::Isometry3d T_support_world =
        d.scene->support.T_camera_support.inverse() * synthetic_camera_pose().inverse();
    const Eigen::Vector3d axis =
        T_support_world.linear() * Eigen::Vector3d(std::cos(yaw_world), std::sin(yaw_world), 0);
    return std::atan2(axis.y(), axis.x());
  }
  // Difference of two rectangle yaws (axes without sign), in [0, π/2].
  static double axis_difference(double a, double b) {
    double d = std::fmod(std::abs(a - b), std::numbers::pi);
    return std::min(d, std::numbers::pi - d);
  }

  // Checks one detection against its known object; `z_loss` is the height the detector cuts off at the
  // bottom.
  static void expect_matches(const Detections& d, const Detection& det, const KnownObject& o, double z_loss) {
    SCOPED_TRACE(o.class_name);
    const Eigen::Vector3d c = in_support(d, Eigen::Vector3d(o.position.x(), o.position.y(), o.size.z() / 2));
    EXPECT_NEAR(det.center.x(), c.x(), 0.005);
    EXPECT_NEAR(det.center.y(), c.y(), 0.005);
    EXPECT_NEAR(det.center.z(), c.z() + z_loss / 2, 0.005);
    const double longer = std::max(o.size.x(), o.size.y()), shorter = std::min(o.size.x(), o.size.y());
    EXPECT_NEAR(det.size.x(), longer, 0.006);
    EXPECT_NEAR(det.size.y(), shorter, 0.006);
    EXPECT_NEAR(det.size.z(), o.size.z() - z_loss, 0.005);
    if (!o.cylinder && longer - shorter > 0.02) {  // a square or round footprint has no defined yaw
      const double axis_yaw = o.size.x() >= o.size.y() ? o.yaw : o.yaw + std::numbers::pi / 2;
      EXPECT_LT(axis_difference(det.yaw, yaw_in_support(d, axis_yaw)), 0.03);
    }
    EXPECT_EQ(det.colour, o.colour);
    // The image box holds the projection of the object's top centre.
    const Eigen::Vector3d top_camera =
        synthetic_camera_pose().inverse() * Eigen::Vector3d(o.position.x(), o.position.y(), o.size.z());
    const Eigen::Vector2d uv = synthetic_camera().project(top_camera);
    EXPECT_GE(uv.x(), det.box.x);
    EXPECT_LE(uv.x(), det.box.x + det.box.width);
    EXPECT_GE(uv.y(), det.box.y);
    EXPECT_LE(uv.y(), det.box.y + det.box.height);
  }

  static std::filesystem::path dir_;
};

std::filesystem::path SyntheticScene::dir_;

TEST_F(SyntheticScene, GtInstancesExact) {
  const Detections d = detect("gt_instances", dir_);
  const auto objects = known_objects();
  ASSERT_EQ(d.items.size(), objects.size());
  for (const KnownObject& o : objects) {
    const Detection* det = d.find(o.id);
    ASSERT_NE(det, nullptr) << o.class_name;
    EXPECT_EQ(det->class_name, o.class_name);
    expect_matches(d, *det, o, 0.0);
  }
  // The support frame: origin on the table top, z up.
  const Eigen::Vector3d up = d.scene->support.T_camera_support.linear().col(2);
  EXPECT_GT(up.dot(synthetic_camera_pose().inverse().linear() * Eigen::Vector3d::UnitZ()), 0.9999);
  EXPECT_NEAR(in_support(d, Eigen::Vector3d(0.3, -0.1, 0)).z(), 0.0, 1e-3);
  // The visible table spans most of its 1.2 x 0.8 m (its far part may leave the image).
  EXPECT_GT(d.support_max.x() - d.support_min.x(), 0.9);
  EXPECT_LT(d.support_max.x() - d.support_min.x(), 1.21);
  EXPECT_GT(d.support_max.y() - d.support_min.y(), 0.5);
}

TEST_F(SyntheticScene, EuclideanClustersMatchTheObjects) {
  const Detections truth = detect("gt_instances", dir_);
  const Detections d = detect("euclidean_clusters", dir_);
  const auto objects = known_objects();
  ASSERT_EQ(d.items.size(), objects.size());
  // Match clusters to objects by cloud overlap (same file, same points).
  const Eigen::VectorXi& a = truth.scene->cloud.instance;
  const Eigen::VectorXi& b = d.scene->cloud.instance;
  ASSERT_EQ(a.size(), b.size());
  for (const KnownObject& o : objects) {
    std::map<int, long> common;
    long n_truth = 0;
    for (Eigen::Index i = 0; i < a.size(); ++i) {
      if (a(i) == o.id) ++n_truth, ++common[b(i)];
    }
    int best = 0;
    for (const auto& [id, n] : common) {
      if (id > 1 && (best == 0 || n > common[best])) best = id;
    }
    ASSERT_NE(best, 0) << o.class_name;
    const Detection* det = d.find(best);
    ASSERT_NE(det, nullptr);
    const double iou =
        static_cast<double>(common[best]) / static_cast<double>(n_truth + det->points - common[best]);
    // The clusters leave out the bottom min_height (1 cm) of each object.
    EXPECT_GT(iou, 0.85) << o.class_name;
    EXPECT_EQ(det->class_name, "object");
    expect_matches(d, *det, o, 0.01);
  }
}

TEST_F(SyntheticScene, EuclideanHintsNameClusters) {
  const auto hints = dir_ / "hints.yaml";
  {
    std::ofstream out(hints);
    // A list (not keyed by scene): the book by its position, the mug by a pixel on it.
    const Eigen::Vector3d mug_top = synthetic_camera_pose().inverse() * Eigen::Vector3d(0.32, 0.20, 0.10);
    const Eigen::Vector2d uv = synthetic_camera().project(mug_top);
    const Detections truth = detect("gt_instances", dir_);
    const Detection* book = truth.find(4);
    out << "- { class: book, near: [" << book->center.x() << ", " << book->center.y() << "] }\n"
        << "- { class: mug, pixel: [" << std::lround(uv.x()) << ", " << std::lround(uv.y()) << "] }\n";
  }
  const Detections d = detect("euclidean_clusters", dir_, "{hints: " + hints.string() + "}");
  std::map<std::string, int> named;
  for (const Detection& det : d.items) ++named[det.class_name];
  EXPECT_EQ(named["book"], 1);
  EXPECT_EQ(named["mug"], 1);
  EXPECT_EQ(named["object"], 3);
  std::filesystem::remove(hints);
}

// A table with nothing on it: no detections, and that is not an error.
TEST(SyntheticEmptyTable, NoObjectsIsNotAnError) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("gopla-detector-empty-" + std::to_string(::getpid()));
  write_synthetic_scene(dir, {});
  for (const char* plugin : {"gt_instances", "euclidean_clusters"}) {
    const Detections d = detect(plugin, dir);
    EXPECT_TRUE(d.items.empty()) << plugin;
    EXPECT_NE(d.scene, nullptr) << plugin;
    EXPECT_GT(d.support_max.x() - d.support_min.x(), 0.9) << plugin;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gopla::test
