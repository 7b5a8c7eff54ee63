// The meshes and camera of a layout as every consumer builds them (renderer,
// labels, refinement): one definition, so that what is rendered, labelled and
// collision-checked is the same geometry.
#include <map>
#include <mutex>

#include "gopla/geometry/layout.hpp"
#include "gopla/geometry/mesh_io.hpp"
#include "gopla/geometry/procedural.hpp"

namespace gopla::geometry {

namespace {

// Mesh files are parsed by assimp once per process: generated data sets reuse
// a handful of user meshes thousands of times.
Mesh cached_file_mesh(const std::filesystem::path& file) {
  static std::mutex mutex;
  static std::map<std::filesystem::path, Mesh> cache;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    if (auto it = cache.find(file); it != cache.end()) return it->second;
  }
  Mesh mesh = rest_on_ground(load_mesh(file));
  const std::lock_guard<std::mutex> lock(mutex);
  return cache.emplace(file, std::move(mesh)).first->second;
}

}  // namespace

Mesh layout_object_mesh(const LayoutObject& object) {
  Mesh mesh = object.mesh.empty() ? make_procedural_mesh(object.category, object.seed)
                                  : cached_file_mesh(object.mesh);
  if (object.size) {
    const Eigen::Vector3f have = mesh.bounds().sizes();
    const Eigen::Vector3f scale = object.size->cast<float>().cwiseQuotient(have.cwiseMax(1e-6f));
    mesh.vertices = scale.asDiagonal() * mesh.vertices;
    mesh = rest_on_ground(std::move(mesh));
  }
  return mesh;
}

std::string layout_object_source(const LayoutObject& object) {
  if (!object.mesh.empty()) return "file:" + object.mesh.string();
  return "procedural:" + object.category + ":" + std::to_string(object.seed);
}

Eigen::Isometry3d layout_camera_pose(const LayoutCamera& camera) {
  const Eigen::Vector3d z = (camera.target - camera.eye).normalized();  // optical axis
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());
  if (x.norm() < 1e-9) x = Eigen::Vector3d::UnitX();  // looking straight down
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);  // image down
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << x, y, z;
  T.translation() = camera.eye;
  return T;
}

}  // namespace gopla::geometry
