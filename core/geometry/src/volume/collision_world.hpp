// Private: the state of a CollisionWorld, shared by its mesh side
// (collision.cpp, FCL) and its cloud side (collision_cloud.cpp, PCL), which
// are kept in separate translation units so that neither pulls in the other's
// headers.
#pragma once

#include <memory>
#include <vector>

#include "gopla/geometry/collision.hpp"

namespace gopla::geometry {

namespace detail {
struct CloudIndex;  // defined in collision_cloud.cpp
struct CloudIndexDeleter {
  void operator()(CloudIndex* index) const;
};

struct SceneMesh {
  CollisionMesh mesh;
  Eigen::Isometry3d T_world_mesh;
  Eigen::Isometry3d T_mesh_world;
  int instance = 0;
  Eigen::AlignedBox3d world_bounds;
};
}  // namespace detail

struct CollisionWorld::Impl {
  std::vector<detail::SceneMesh> meshes;
  std::unique_ptr<detail::CloudIndex, detail::CloudIndexDeleter> cloud;
};

}  // namespace gopla::geometry
