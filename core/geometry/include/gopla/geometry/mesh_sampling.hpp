// Area-weighted uniform sampling of a mesh surface.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "gopla/types/mesh.hpp"

namespace gopla::geometry {

struct SurfaceSamples {
  Eigen::Matrix3Xf points;   // on the surface
  Eigen::Matrix3Xf normals;  // unit face normals (counter-clockwise faces: outward)
  std::vector<int> faces;    // the triangle each sample lies on
};

// `count` points uniformly distributed over the surface area: a triangle is
// chosen with probability proportional to its area, then a uniform
// barycentric point on it. Deterministic from `seed` (the same on every
// platform: no standard-library distributions). Throws InputError when the
// mesh is empty or has no area.
[[nodiscard]] SurfaceSamples sample_surface(const Mesh& mesh, Eigen::Index count, std::uint64_t seed = 0);

}  // namespace gopla::geometry
