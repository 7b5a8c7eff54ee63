// A rendered tabletop with known objects (positions, sizes, yaws, colours),
// written as a scene directory: the exact answers for both detectors.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "gopla/geometry/procedural.hpp"
#include "gopla/geometry/render.hpp"
#include "gopla/geometry/scene_io.hpp"

namespace gopla::test {

struct KnownObject {
  int id;
  std::string class_name;
  Eigen::Vector3d size;      // x, y, z of the object's own box (world, before yaw)
  Eigen::Vector2d position;  // world x, y of its centre on the table (table top at z = 0)
  double yaw;                // world, radians
  geometry::Rgb rgb;
  std::string colour;
  bool cylinder = false;  // size.x = diameter
};

inline std::vector<KnownObject> known_objects() {
  return {
      {2, "box", {0.20, 0.10, 0.08}, {-0.25, 0.05}, 0.5236, {200, 30, 30}, "red"},
      {3, "can", {0.08, 0.08, 0.12}, {0.15, -0.05}, 0.0, {30, 60, 200}, "blue", true},
      {4, "book", {0.24, 0.16, 0.03}, {0.05, 0.25}, -0.349, {40, 160, 60}, "green"},
      {5, "milk carton", {0.07, 0.07, 0.20}, {-0.05, -0.15}, 0.0, {230, 210, 40}, "yellow"},
      {6, "mug", {0.09, 0.09, 0.10}, {0.32, 0.20}, 0.0, {245, 245, 245}, "white", true},
  };
}

// Camera 0.6 m above the table, 0.7 m in front of its centre, looking at a
// point just behind the centre (OpenCV axes: x right, y down, z forward).
inline Eigen::Isometry3d synthetic_camera_pose() {
  const Eigen::Vector3d eye(0, -0.7, 0.6), target(0, 0.05, 0);
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << x, y, z;
  T.translation() = eye;
  return T;
}

inline CameraIntrinsics synthetic_camera() {
  CameraIntrinsics cam;
  cam.fx = cam.fy = 525;
  cam.cx = 319.5, cam.cy = 239.5;
  cam.width = 640, cam.height = 480;
  return cam;
}

// Renders the table (instance 1, the support) with `objects` on it into `directory`.
inline void write_synthetic_scene(const std::filesystem::path& directory,
                                  const std::vector<KnownObject>& objects) {
  geometry::Renderer renderer;
  const int table =
      renderer.add_asset(geometry::make_box_mesh({1.2f, 0.8f, 0.04f}), geometry::BvhBuild::Fast);
  renderer.add_instance(table, Eigen::Isometry3d(Eigen::Translation3d(0, 0, -0.02)), 1, "table",
                        geometry::Rgb(170, 150, 120));
  for (const KnownObject& o : objects) {
    const Mesh mesh = o.cylinder ? geometry::make_cylinder_mesh(static_cast<float>(o.size.x() / 2),
                                                                static_cast<float>(o.size.z()), 48)
                                 : geometry::make_box_mesh(o.size.cast<float>());
    const int asset = renderer.add_asset(mesh, geometry::BvhBuild::Fast);
    const double lift = o.cylinder ? 0.0 : o.size.z() / 2;  // boxes are centred, cylinders stand on z = 0
    const Eigen::Isometry3d pose = Eigen::Translation3d(o.position.x(), o.position.y(), lift) *
                                   Eigen::AngleAxisd(o.yaw, Eigen::Vector3d::UnitZ());
    renderer.add_instance(asset, pose, static_cast<std::uint16_t>(o.id), o.class_name, o.rgb);
  }
  Scene scene;
  scene.frame = renderer.render(synthetic_camera(), synthetic_camera_pose());
  scene.support_instance = 1;
  geometry::write_scene(scene, directory);
}

}  // namespace gopla::test
