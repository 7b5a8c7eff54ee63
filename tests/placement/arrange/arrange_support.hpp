// Shared pieces of the arrangement tests: layouts rendered to scene folders,
// the offline placer, and independent checks of placed objects.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "gopla/geometry/layout.hpp"
#include "gopla/place/placer.hpp"

namespace gopla_testing {

namespace fs = std::filesystem;

// A fresh folder under the temp folder, unique to this process.
fs::path test_dir(const std::string& name);

struct RenderedScene {
  fs::path dir;  // the scene folder
  gopla::geometry::Layout layout;
  gopla::geometry::RenderedLayout rendered;
};
// Renders `layout` and writes it as a scene folder `dir`.
RenderedScene render_to(const gopla::geometry::Layout& layout, const fs::path& dir);

// The offline pipeline with the test build's plugins, plus overrides.
gopla::Placer offline_placer(const std::vector<std::string>& overrides = {});

// Angle (degrees, in [0, 180]) between the direction from `from` to `to` (x, y)
// and the relation's direction.
double direction_error_degrees(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                               gopla::Relation relation);

// An object's surface, densely sampled, in the world frame.
Eigen::Matrix3Xf world_surface(const gopla::Mesh& mesh, const Eigen::Isometry3d& T_world_object);

}  // namespace gopla_testing
