// geometry::insert_object on its own: the object wins where it is nearer than
// the scene, stays hidden where the scene is nearer, and is named and counted.
#include <gtest/gtest.h>

#include <algorithm>

#include "gopla/geometry/procedural.hpp"
#include "gopla/geometry/scene_insertion.hpp"
#include "gopla/kernel/error.hpp"

namespace {

// A 64x48 frame looking at a wall 1 m away, with one instance (the wall, id 1).
gopla::Scene wall_scene() {
  gopla::Scene scene;
  scene.frame.camera = {60.0, 60.0, 31.5, 23.5, 64, 48, 0.001};
  scene.frame.depth = gopla::DepthImage(64, 48, 1, 1000);
  scene.frame.rgb = gopla::RgbImage(64, 48, 3, 50);
  scene.frame.instances = gopla::InstanceImage(64, 48, 1, 1);
  scene.frame.classes = {{1, "wall"}};
  scene.support_instance = 1;
  return scene;
}

long count_of(const gopla::Scene& scene, int id) {
  return std::count(scene.frame.instances.data.begin(), scene.frame.instances.data.end(),
                    static_cast<std::uint16_t>(id));
}

TEST(SceneInsertion, TheNearerSurfaceWinsAndTheObjectIsNamed) {
  gopla::Scene scene = wall_scene();
  EXPECT_EQ(gopla::geometry::next_instance_id(scene), 2);
  const gopla::Mesh box = gopla::geometry::make_box_mesh({0.2f, 0.2f, 0.2f});
  Eigen::Isometry3d in_front = Eigen::Isometry3d::Identity();
  in_front.translation() = Eigen::Vector3d(0, 0, 0.5);
  const auto inserted = gopla::geometry::insert_object(scene, box, in_front, 2, "box",
                                                       Eigen::Matrix<std::uint8_t, 3, 1>(255, 0, 0));
  EXPECT_EQ(inserted.instance_id, 2);
  EXPECT_GT(inserted.pixels, 100);
  EXPECT_EQ(count_of(scene, 2), inserted.pixels);
  EXPECT_EQ(scene.frame.classes.at(2), "box");
  EXPECT_EQ(scene.frame.instances.at(32, 24), 2);
  EXPECT_NEAR(scene.frame.depth.at(32, 24), 400, 2);  // the box's front face, 0.5 - 0.1 m
  EXPECT_GT(scene.frame.rgb.at(32, 24, 0), 100);
  EXPECT_EQ(scene.frame.depth.at(0, 0), 1000);  // the wall around it is untouched
  EXPECT_EQ(scene.cloud.size(), 64 * 48);
  EXPECT_TRUE(scene.cloud.has_instance());
  EXPECT_EQ(gopla::geometry::next_instance_id(scene), 3);

  // Behind the wall: hidden, nothing changes but the name.
  Eigen::Isometry3d behind = Eigen::Isometry3d::Identity();
  behind.translation() = Eigen::Vector3d(0, 0, 2.0);
  EXPECT_EQ(gopla::geometry::insert_object(scene, box, behind, 3, "hidden box").pixels, 0);
  EXPECT_EQ(count_of(scene, 3), 0);
  EXPECT_EQ(scene.frame.classes.at(3), "hidden box");
}

TEST(SceneInsertion, TakenOrInvalidIdsAndEmptyMeshesAreRefused) {
  gopla::Scene scene = wall_scene();
  const gopla::Mesh box = gopla::geometry::make_box_mesh({0.1f, 0.1f, 0.1f});
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation().z() = 0.5;
  EXPECT_THROW((void)gopla::geometry::insert_object(scene, box, T, 1, "x"), gopla::InputError);
  EXPECT_THROW((void)gopla::geometry::insert_object(scene, box, T, 0, "x"), gopla::InputError);
  EXPECT_THROW((void)gopla::geometry::insert_object(scene, box, T, 70000, "x"), gopla::InputError);
  EXPECT_THROW((void)gopla::geometry::insert_object(scene, gopla::Mesh{}, T, 5, "x"), gopla::InputError);
  gopla::Scene no_camera;
  EXPECT_THROW((void)gopla::geometry::insert_object(no_camera, box, T, 2, "x"), gopla::InputError);
}

}  // namespace
