#include "arrange_support.hpp"

#include <cmath>
#include <numbers>

#include <unistd.h>

#include "gopla/geometry/mesh_sampling.hpp"
#include "gopla/geometry/scene_io.hpp"

namespace gopla_testing {

fs::path test_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("gopla-arrange-test-" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

RenderedScene render_to(const gopla::geometry::Layout& layout, const fs::path& dir) {
  RenderedScene out;
  out.dir = dir;
  out.layout = layout;
  out.rendered = gopla::geometry::render_layout(layout);
  gopla::geometry::write_scene(out.rendered.scene, dir);
  return out;
}

gopla::Placer offline_placer(const std::vector<std::string>& overrides) {
  gopla::PlacerOptions options;
  options.plugin_paths = {GOPLA_PLUGIN_DIR};
  for (std::size_t k = 0; k < overrides.size(); ++k)
    options.overrides.push_back({overrides[k], static_cast<int>(k) + 1});
  return gopla::Placer(fs::path(GOPLA_SOURCE_DIR) / "pipelines/gopla-offline.yaml", options);
}

double direction_error_degrees(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                               gopla::Relation relation) {
  const Eigen::Vector2d d = to - from;
  const double angle = std::atan2(d.y(), d.x());
  return std::abs(std::remainder(angle - *gopla::relation_angle(relation), 2 * std::numbers::pi)) * 180 /
         std::numbers::pi;
}

Eigen::Matrix3Xf world_surface(const gopla::Mesh& mesh, const Eigen::Isometry3d& T_world_object) {
  const Eigen::Matrix3Xf local = gopla::geometry::sample_surface(mesh, 4096, 5).points;
  return T_world_object.cast<float>() * local;
}

}  // namespace gopla_testing
