// gt_instances on every mOSD frame: the labelled instances with their classes
// from objects.yaml, plausible footprints, masks equal to the detections.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <numbers>
#include <set>

#include <gtest/gtest.h>

#include "detector_fixture.hpp"
#include "gopla/geometry/colour_names.hpp"
#include "gopla/geometry/scene_io.hpp"

namespace gopla::test {
namespace {

class GtInstancesMosd : public ::testing::TestWithParam<std::string> {};

TEST_P(GtInstancesMosd, MatchesObjectsYaml) {
  GOPLA_REQUIRE_MOSD(file, GetParam());
  const std::map<int, std::string> expected =
      geometry::read_class_names(mosd_dir() / "objects.yaml", GetParam());
  const auto start = std::chrono::steady_clock::now();
  const Detections d = detect("gt_instances", file);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::cout << GetParam() << ": " << d.items.size() << " detections in " << ms << " ms\n";

  ASSERT_EQ(d.items.size(), expected.size());
  ASSERT_NE(d.scene, nullptr);
  const Scene& scene = *d.scene;
  const auto& palette = geometry::colour_palette();
  for (const Detection& det : d.items) {
    SCOPED_TRACE("instance " + std::to_string(det.id) + " " + det.class_name);
    ASSERT_TRUE(expected.count(det.id));
    EXPECT_EQ(det.class_name, expected.at(det.id));
    EXPECT_GE(det.points, 30);
    // Sizes of household objects seen from one side (a partial view shrinks them, never grows them).
    EXPECT_GE(det.size.x(), det.size.y());
    EXPECT_GT(det.size.y(), 0.01);
    EXPECT_LT(det.size.x(), 0.6);
    EXPECT_GT(det.size.z(), 0.005);
    EXPECT_LT(det.size.z(), 0.45);
    EXPECT_GT(det.center.z(), 0.0);
    EXPECT_GT(det.yaw, -std::numbers::pi / 2 - 1e-9);
    EXPECT_LE(det.yaw, std::numbers::pi / 2 + 1e-9);
    EXPECT_NE(std::find(palette.begin(), palette.end(), det.colour), palette.end()) << det.colour;
    EXPECT_GE(det.box.x, 0);
    EXPECT_GE(det.box.y, 0);
    EXPECT_GT(det.box.width, 0);
    EXPECT_GT(det.box.height, 0);
    EXPECT_LE(det.box.x + det.box.width, scene.frame.camera.width);
    EXPECT_LE(det.box.y + det.box.height, scene.frame.camera.height);
    // On the table: the centre lies within the support's extent (objects may overhang it, or hide its
    // edge from the camera).
    EXPECT_GT(det.center.x(), d.support_min.x() - 0.1);
    EXPECT_LT(det.center.x(), d.support_max.x() + 0.1);
    EXPECT_GT(det.center.y(), d.support_min.y() - 0.1);
    EXPECT_LT(det.center.y(), d.support_max.y() + 0.1);
  }
  // The support: a desk of at least 50 x 30 cm seen around the objects.
  EXPECT_GT(d.support_max.x() - d.support_min.x(), 0.5);
  EXPECT_GT(d.support_max.y() - d.support_min.y(), 0.3);

  // The masks are the detections: cloud ids are 0, the support, or a detection with its point count.
  std::map<int, long> counts;
  for (Eigen::Index i = 0; i < scene.cloud.size(); ++i) ++counts[scene.cloud.instance(i)];
  for (const auto& [id, n] : counts) {
    if (id == 0 || id == scene.support_instance) continue;
    const Detection* det = d.find(id);
    ASSERT_NE(det, nullptr) << "cloud id " << id << " has no detection";
    EXPECT_EQ(det->points, n);
  }
  std::set<int> image_ids(scene.frame.instances.data.begin(), scene.frame.instances.data.end());
  for (const int id : image_ids) {
    EXPECT_TRUE(id == 0 || id == scene.support_instance || d.find(id) != nullptr) << "image id " << id;
  }
}

INSTANTIATE_TEST_SUITE_P(Frames, GtInstancesMosd, ::testing::ValuesIn(mosd_frames()),
                         [](const auto& info) { return info.param; });

// The values `gopla scene info` shows for test62 (footprint centres), within the
// difference between a hull's centroid and its rectangle's centre.
TEST(GtInstancesTest62, KnownObjects) {
  GOPLA_REQUIRE_MOSD(file, "test62");
  const Detections d = detect("gt_instances", file);
  for (const Detection& det : d.items) {
    std::cout << "  " << det.id << " " << det.class_name << " (" << det.colour << ") at "
              << det.center.transpose() << " size " << det.size.transpose() << " yaw " << det.yaw << "\n";
  }
  ASSERT_EQ(d.items.size(), 14u);
  const Detection* bowl = d.find(15);
  ASSERT_NE(bowl, nullptr);
  EXPECT_EQ(bowl->class_name, "bowl");
  EXPECT_NEAR(bowl->center.x(), 0.241, 0.015);
  EXPECT_NEAR(bowl->center.y(), 0.053, 0.015);
  EXPECT_NEAR(bowl->size.x(), 0.199, 0.015);
  EXPECT_NEAR(bowl->size.y(), 0.193, 0.015);
  EXPECT_NEAR(bowl->size.z(), 0.091, 0.005);
  EXPECT_EQ(bowl->points, 8981);
  const Detection* milk = d.find(12);
  ASSERT_NE(milk, nullptr);
  EXPECT_EQ(milk->class_name, "milk carton");
  EXPECT_NEAR(milk->center.x(), 0.008, 0.015);
  EXPECT_NEAR(milk->center.y(), 0.051, 0.015);
  EXPECT_NEAR(milk->size.z(), 0.204, 0.005);
  // The bottle lies on its side: long and low.
  const Detection* bottle = d.find(2);
  ASSERT_NE(bottle, nullptr);
  EXPECT_EQ(bottle->class_name, "bottle");
  EXPECT_NEAR(bottle->size.x(), 0.222, 0.02);
  EXPECT_LT(bottle->size.z(), 0.06);
  // The can stands on the cereal box: its centre is high above the table.
  EXPECT_GT(d.find(10)->center.z(), 0.2);
}

// Class names from the request override those beside the scene.
TEST(GtInstancesTest62, RequestObjectsOverride) {
  GOPLA_REQUIRE_MOSD(file, "test62");
  const auto dir = std::filesystem::temp_directory_path() / "gopla-detector-objects";
  std::filesystem::create_directories(dir);
  const auto names = dir / "names.yaml";
  {
    std::ofstream out(names);
    out << "test62: {15: salad bowl, 3: cup}\n";
  }
  Request request;
  request.scene = file;
  request.objects = names;
  const Detections d = detect("gt_instances", request);
  EXPECT_EQ(d.find(15)->class_name, "salad bowl");
  EXPECT_EQ(d.find(3)->class_name, "cup");
  EXPECT_EQ(d.find(2)->class_name, "object");  // not named in that file
  // min_points drops the small instances, and clears them from the masks.
  const Detections big = detect("gt_instances", file, "{min_points: 6000}");
  for (const Detection& det : big.items) EXPECT_GE(det.points, 6000);
  EXPECT_LT(big.items.size(), 14u);
  EXPECT_GT(big.items.size(), 2u);
  for (Eigen::Index i = 0; i < big.scene->cloud.size(); ++i) {
    const int id = big.scene->cloud.instance(i);
    ASSERT_TRUE(id == 0 || id == 1 || big.find(id) != nullptr);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gopla::test
