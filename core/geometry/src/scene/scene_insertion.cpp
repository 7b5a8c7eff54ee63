#include "gopla/geometry/scene_insertion.hpp"

#include <algorithm>
#include <limits>

#include "gopla/geometry/backproject.hpp"
#include "gopla/geometry/render.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::geometry {

int next_instance_id(const Scene& scene) {
  int largest = std::max(scene.support_instance, 1);
  if (!scene.frame.classes.empty()) largest = std::max(largest, scene.frame.classes.rbegin()->first);
  for (const std::uint16_t id : scene.frame.instances.data) largest = std::max(largest, static_cast<int>(id));
  return largest + 1;
}

InsertedObject insert_object(Scene& scene, const Mesh& mesh, const Eigen::Isometry3d& T_camera_object,
                             int instance_id, const std::string& class_name,
                             const std::optional<Eigen::Matrix<std::uint8_t, 3, 1>>& colour) {
  Frame& frame = scene.frame;
  const CameraIntrinsics& camera = frame.camera;
  if (!camera.valid()) throw InputError("insert_object: the scene has no valid camera");
  if (instance_id < 1 || instance_id > std::numeric_limits<std::uint16_t>::max())
    throw InputError("insert_object: instance id " + std::to_string(instance_id) + " is outside 1..65535");
  if (frame.classes.count(instance_id) != 0 || instance_id == scene.support_instance)
    throw InputError("insert_object: instance id " + std::to_string(instance_id) + " is taken");
  const auto pixel_count = static_cast<std::size_t>(camera.width) * camera.height;
  if (frame.depth.data.size() != pixel_count)
    throw InputError("insert_object: the depth image does not match the camera");

  // The object alone, seen from the scene's camera (camera frame = world frame).
  Renderer renderer;
  renderer.add_instance(renderer.add_asset(mesh, BvhBuild::Fast), T_camera_object,
                        static_cast<std::uint16_t>(instance_id), class_name, colour);
  RenderOptions options;
  options.rgb = !frame.rgb.empty();
  const Frame object = renderer.render(camera, Eigen::Isometry3d::Identity(), options);

  if (frame.instances.data.size() != pixel_count)
    frame.instances = InstanceImage(camera.width, camera.height, 1, 0);
  InsertedObject inserted{instance_id, 0};
  for (std::size_t i = 0; i < pixel_count; ++i) {
    const std::uint16_t z = object.depth.data[i];
    if (z == 0) continue;
    const std::uint16_t scene_z = frame.depth.data[i];
    if (scene_z != 0 && scene_z <= z) continue;  // the scene is nearer: the object is hidden there
    frame.depth.data[i] = z;
    frame.instances.data[i] = static_cast<std::uint16_t>(instance_id);
    if (options.rgb) std::copy_n(&object.rgb.data[i * 3], 3, &frame.rgb.data[i * 3]);
    ++inserted.pixels;
  }
  frame.classes[instance_id] = class_name;
  scene.cloud = backproject(frame);
  return inserted;
}

}  // namespace gopla::geometry
