// Mesh-mesh collision and distance for batches of poses, with FCL.
#include "gopla/geometry/collision.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include "volume/collision_world.hpp"
#include "gopla/kernel/error.hpp"
#include "volume/tsdf_triangle.hpp"

namespace gopla::geometry {

using Bvh = fcl::BVHModel<fcl::OBBRSSd>;

struct CollisionMesh::Impl {
  std::shared_ptr<Bvh> bvh;
  detail::WeldedMesh welded;  // for containment tests (closed meshes only)
  Eigen::AlignedBox3d bounds;
};

namespace {

std::shared_ptr<const CollisionMesh::Impl> build(const Mesh& mesh) {
  if (mesh.empty() || mesh.vertices.cols() == 0) throw InputError("collision mesh: the mesh is empty");
  if (!mesh.vertices.allFinite()) throw InputError("collision mesh: the mesh has a non-finite vertex");
  if (mesh.faces.minCoeff() < 0 || mesh.faces.maxCoeff() >= mesh.vertices.cols()) {
    throw InputError("collision mesh: a face index lies outside the mesh's " +
                     std::to_string(mesh.vertices.cols()) + " vertices");
  }
  auto impl = std::make_shared<CollisionMesh::Impl>();
  impl->welded = detail::weld(mesh);
  if (impl->welded.faces.empty()) throw InputError("collision mesh: every face is degenerate");
  std::vector<fcl::Vector3d> vertices(impl->welded.vertices.begin(), impl->welded.vertices.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(impl->welded.faces.size());
  for (const Eigen::Vector3i& f : impl->welded.faces) triangles.emplace_back(f[0], f[1], f[2]);
  for (const Eigen::Vector3d& v : vertices) impl->bounds.extend(v);
  impl->bvh = std::make_shared<Bvh>();
  impl->bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
  impl->bvh->addSubModel(vertices, triangles);
  impl->bvh->endModel();
  if (!impl->welded.closed) impl->welded = {};  // no inside: containment is not tested
  return impl;
}

Eigen::AlignedBox3d transformed_box(const Eigen::AlignedBox3d& box, const Eigen::Isometry3d& T) {
  // Centre and half-extent through |R|: the tight box of the transformed box.
  const Eigen::Vector3d centre = T * box.center();
  const Eigen::Vector3d half = T.linear().cwiseAbs() * (0.5 * box.sizes());
  return {centre - half, centre + half};
}

double box_distance(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b) {
  const Eigen::Vector3d gap = (a.min() - b.max()).cwiseMax(b.min() - a.max()).cwiseMax(0.0);
  return gap.norm();
}

bool ignored(const std::vector<int>& ignore, int instance) {
  return std::find(ignore.begin(), ignore.end(), instance) != ignore.end();
}

// One mesh wholly inside the other (the surfaces do not meet, so FCL reports nothing).
bool contained(const CollisionMesh::Impl& object, const Eigen::Isometry3d& T_world_object,
               const detail::SceneMesh& scene) {
  const CollisionMesh::Impl& other = scene.mesh.impl();
  if (!object.welded.faces.empty() && !other.welded.faces.empty()) {
    const Eigen::Vector3d object_vertex =
        scene.T_mesh_world * (T_world_object * object.welded.vertices.front());
    if (detail::winding_number(other.welded, object_vertex) != 0) return true;
    const Eigen::Vector3d scene_vertex =
        T_world_object.inverse() * (scene.T_world_mesh * other.welded.vertices.front());
    if (detail::winding_number(object.welded, scene_vertex) != 0) return true;
  }
  return false;
}

void check_poses(const std::vector<Eigen::Isometry3d>& poses) {
  for (std::size_t p = 0; p < poses.size(); ++p) {
    if (!poses[p].matrix().allFinite()) {
      throw InputError("collision: pose " + std::to_string(p) + " is not finite");
    }
  }
}

}  // namespace

CollisionMesh::CollisionMesh(const Mesh& mesh) : impl_(build(mesh)) {}
CollisionMesh::~CollisionMesh() = default;
CollisionMesh::CollisionMesh(const CollisionMesh&) = default;
CollisionMesh& CollisionMesh::operator=(const CollisionMesh&) = default;
CollisionMesh::CollisionMesh(CollisionMesh&&) noexcept = default;
CollisionMesh& CollisionMesh::operator=(CollisionMesh&&) noexcept = default;
const Eigen::AlignedBox3d& CollisionMesh::bounds() const {
  return impl_->bounds;
}
bool CollisionMesh::closed() const {
  return !impl_->welded.faces.empty();
}
long CollisionMesh::triangle_count() const {
  return impl_->bvh->num_tris;
}

CollisionWorld::CollisionWorld() : impl_(std::make_unique<Impl>()) {}
CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

void CollisionWorld::add_mesh(const CollisionMesh& mesh, const Eigen::Isometry3d& T_world_mesh,
                              int instance_id) {
  if (!T_world_mesh.matrix().allFinite()) throw InputError("collision world: the mesh pose is not finite");
  impl_->meshes.push_back({mesh, T_world_mesh, T_world_mesh.inverse(), instance_id,
                           transformed_box(mesh.bounds(), T_world_mesh)});
}

void CollisionWorld::add_mesh(const Mesh& mesh, const Eigen::Isometry3d& T_world_mesh, int instance_id) {
  add_mesh(CollisionMesh(mesh), T_world_mesh, instance_id);
}

std::size_t CollisionWorld::mesh_count() const {
  return impl_->meshes.size();
}

std::vector<bool> CollisionWorld::collides(const CollisionMesh& object,
                                           const std::vector<Eigen::Isometry3d>& T_world_object,
                                           const MeshQuery& query) const {
  check_poses(T_world_object);
  std::vector<bool> out(T_world_object.size(), false);
  const fcl::CollisionRequestd request;  // one contact is enough
  for (std::size_t p = 0; p < T_world_object.size(); ++p) {
    const Eigen::Isometry3d& T = T_world_object[p];
    const Eigen::AlignedBox3d box = transformed_box(object.bounds(), T);
    for (const detail::SceneMesh& scene : impl_->meshes) {
      if (ignored(query.ignore_instances, scene.instance) || !box.intersects(scene.world_bounds)) continue;
      fcl::CollisionResultd result;
      fcl::collide(object.impl().bvh.get(), T, scene.mesh.impl().bvh.get(), scene.T_world_mesh, request,
                   result);
      if (result.isCollision() || contained(object.impl(), T, scene)) {
        out[p] = true;
        break;
      }
    }
  }
  return out;
}

std::vector<double> CollisionWorld::distances(const CollisionMesh& object,
                                              const std::vector<Eigen::Isometry3d>& T_world_object,
                                              const MeshQuery& query) const {
  check_poses(T_world_object);
  std::vector<double> out(T_world_object.size(), std::numeric_limits<double>::infinity());
  const fcl::DistanceRequestd request;
  std::vector<std::pair<double, const detail::SceneMesh*>> candidates;
  for (std::size_t p = 0; p < T_world_object.size(); ++p) {
    const Eigen::Isometry3d& T = T_world_object[p];
    const Eigen::AlignedBox3d box = transformed_box(object.bounds(), T);
    // Nearest boxes first: the box distance is a lower bound, so once it reaches the best so far, stop.
    candidates.clear();
    for (const detail::SceneMesh& scene : impl_->meshes) {
      if (!ignored(query.ignore_instances, scene.instance)) {
        candidates.emplace_back(box_distance(box, scene.world_bounds), &scene);
      }
    }
    std::sort(candidates.begin(), candidates.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    double best = std::numeric_limits<double>::infinity();
    for (const auto& [bound, scene_mesh] : candidates) {
      if (bound >= best) break;
      const detail::SceneMesh& scene = *scene_mesh;
      fcl::DistanceResultd result;
      double d = fcl::distance(object.impl().bvh.get(), T, scene.mesh.impl().bvh.get(), scene.T_world_mesh,
                               request, result);
      // FCL reports meshes whose surfaces cross with a non-positive distance;
      // nested meshes do not touch and need the containment test.
      if (d <= 0 || (box.intersects(scene.world_bounds) && contained(object.impl(), T, scene))) d = 0;
      best = std::min(best, d);
      if (best == 0) break;
    }
    out[p] = best;
  }
  return out;
}

std::vector<Eigen::Isometry3d> placement_poses(const PoseBatch& poses,
                                               const Eigen::Isometry3d& T_world_support,
                                               const Eigen::VectorXd* heights) {
  if (heights != nullptr && heights->size() != poses.size()) {
    throw InputError("placement poses: " + std::to_string(poses.size()) + " poses but " +
                     std::to_string(heights->size()) + " heights");
  }
  std::vector<Eigen::Isometry3d> out;
  out.reserve(static_cast<std::size_t>(poses.size()));
  for (Eigen::Index p = 0; p < poses.size(); ++p) {
    Eigen::Isometry3d T_support_object = Eigen::Isometry3d::Identity();
    T_support_object.linear() =
        Eigen::AngleAxisd(poses.poses(p, 2), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T_support_object.translation() << poses.poses(p, 0), poses.poses(p, 1),
        heights != nullptr ? (*heights)[p] : 0.0;
    out.push_back(T_world_support * T_support_object);
  }
  return out;
}

}  // namespace gopla::geometry
