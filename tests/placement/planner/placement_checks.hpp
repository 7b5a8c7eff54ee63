// Independent checks of a placed pose for the planner tests: fresh surface
// samples of the object against the scene cloud (not the planners' own
// validator), and the footprint's corners against the detected support.
#pragma once

#include <Eigen/Geometry>

#include "gopla/geometry/collision.hpp"
#include "gopla/geometry/mesh_sampling.hpp"
#include "gopla/placement/object_source.hpp"
#include "gopla/types/scene.hpp"
#include "stage_fixture.hpp"

namespace gopla::test {

// Does the placed object, sampled anew, come within `tolerance` of a scene
// point other than the support's? Checked on the whole camera-frame cloud.
inline bool collides_with_scene(const TableScene& scene, const Eigen::Matrix4d& T_camera_object,
                                double tolerance) {
  const Scene& s = *scene.detections.scene;
  geometry::CollisionWorld world;
  world.set_cloud(s.cloud, {s.support_instance});
  const auto model = placement::object_model_for(scene.request);
  // T_CO is the pose of the file's frame: the file's mesh is what it moves.
  const Eigen::Matrix3Xf points = geometry::sample_surface(model->file_mesh(), 4096, /*seed=*/99).points;
  geometry::CloudQuery query;
  query.tolerance = tolerance;
  query.ignore_instances = {s.support_instance};
  return world.cloud_collides(points, {Eigen::Isometry3d(T_camera_object)}, query).front();
}

// Are the object's footprint corners within the detected support's extent?
inline bool on_support(const TableScene& scene, const Eigen::Matrix4d& T_support_object) {
  const auto model = placement::object_model_for(scene.request);
  const Eigen::Vector3d size = model->size().cast<double>();
  // The footprint's corners are in the model frame, the pose is of the file's frame.
  const Eigen::Matrix4d T_support_model = T_support_object * model->T_model_file.inverse().matrix();
  const Eigen::Vector2d lo = scene.detections.support_min, hi = scene.detections.support_max;
  for (const double sx : {-0.5, 0.5}) {
    for (const double sy : {-0.5, 0.5}) {
      const Eigen::Vector4d corner = T_support_model * Eigen::Vector4d(sx * size.x(), sy * size.y(), 0, 1);
      if ((corner.head<2>().array() < lo.array()).any() || (corner.head<2>().array() > hi.array()).any())
        return false;
    }
  }
  return true;
}

}  // namespace gopla::test
