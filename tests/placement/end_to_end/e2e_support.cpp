#include "e2e_support.hpp"

#include <cmath>
#include <fstream>
#include <numbers>

#include <unistd.h>

#include "gopla/geometry/collision.hpp"
#include "gopla/geometry/mesh_sampling.hpp"
#include "gopla/geometry/scene_io.hpp"
#include "gopla/geometry/support.hpp"
#include "gopla/placement/object_source.hpp"
#include "gopla/types/scene.hpp"

namespace gopla_testing {

namespace {
// The object as its file (or `gopla mesh export CATEGORY`) has it: T_CO moves that frame.
gopla::Mesh object_mesh(const gopla::PlaceResult& r) {
  return gopla::placement::object_model_for(r.request)->file_mesh();
}
}  // namespace

RenderedScene render_scene(const std::string& name, const std::string& layout_yaml) {
  const fs::path base = fs::temp_directory_path() / ("gopla-e2e-" + std::to_string(::getpid())) / name;
  fs::create_directories(base);
  const fs::path file = base / "layout.yaml";
  std::ofstream(file) << layout_yaml;
  RenderedScene out;
  out.layout = gopla::geometry::render_layout(gopla::geometry::read_layout(file));
  out.dir = base / "scene";
  gopla::geometry::write_scene(out.layout.scene, out.dir);
  return out;
}

gopla::Placer& offline_placer() {
  static gopla::Placer placer = [] {
    gopla::PlacerOptions options;
    options.plugin_paths = {GOPLA_PLUGIN_DIR};
    return gopla::Placer(fs::path(GOPLA_SOURCE_DIR) / "pipelines/gopla-offline.yaml", options);
  }();
  return placer;
}

gopla::PlaceResult place(const fs::path& scene, const std::string& object, const std::string& instruction) {
  gopla::Request request;
  request.scene = scene;
  request.object = object;
  request.instruction = instruction;
  return offline_placer().place(request);
}

double direction_error_degrees(const gopla::PlaceResult& result, int anchor_id, gopla::Relation relation) {
  const gopla::Detection* anchor = result.detections->find(anchor_id);
  if (anchor == nullptr) return 999;
  const auto& pose = result.pose().pose;
  const double angle = std::atan2(pose.y - anchor->center.y(), pose.x - anchor->center.x());
  const double want = *gopla::relation_angle(relation);
  return std::abs(std::remainder(angle - want, 2 * std::numbers::pi)) * 180 / std::numbers::pi;
}

double clearance_to_layout(const gopla::PlaceResult& result, const RenderedScene& scene) {
  gopla::geometry::CollisionWorld world;
  for (std::size_t i = 0; i < scene.layout.models.size(); ++i) {
    world.add_mesh(scene.layout.models[i].mesh, scene.layout.T_world_object[i], static_cast<int>(i) + 1);
  }
  const Eigen::Isometry3d T_world_object =
      scene.layout.T_world_camera * Eigen::Isometry3d(result.pose().T_camera_object);
  return world.distances(gopla::geometry::CollisionMesh(object_mesh(result)), {T_world_object}).front();
}

bool collides_with_cloud(const gopla::PlaceResult& result, double tolerance) {
  const gopla::Scene& scene = *result.detections->scene;
  // Obstacles: scene points more than 1 cm above the plane, support instance left out.
  std::vector<Eigen::Index> keep;
  for (Eigen::Index i = 0; i < scene.cloud.size(); ++i) {
    if (!scene.cloud.xyz.col(i).allFinite()) continue;
    if (scene.cloud.has_instance() && scene.cloud.instance(i) == scene.support_instance) continue;
    if (gopla::geometry::height_above(scene.support, scene.cloud.xyz.col(i).cast<double>()) <= 0.01) continue;
    keep.push_back(i);
  }
  gopla::geometry::CollisionWorld world;
  world.set_cloud(scene.cloud.select(keep));
  const auto samples = gopla::geometry::sample_surface(object_mesh(result), 4096, 11).points;
  gopla::geometry::CloudQuery query;
  query.tolerance = tolerance;
  Eigen::Isometry3d T_co(result.pose().T_camera_object);
  // Resting on an anchor, its top is the support: judge from just above it.
  if (result.pose().z > 0.005) T_co = T_co * Eigen::Translation3d(0, 0, tolerance + 0.003);
  return world.cloud_collides(samples, {T_co}, query).front();
}

}  // namespace gopla_testing
