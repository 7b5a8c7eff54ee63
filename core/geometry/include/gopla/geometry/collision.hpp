// Collision checks for batches of candidate poses of one object: against the
// scene's meshes (FCL, OBBRSS bounding-volume hierarchies) and against the
// scene's point cloud with a tolerance (PCL k-d tree; DESIGN §7: a collision is
// any object surface point within 1 cm of a scene point other than the support).
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "gopla/types/mesh.hpp"
#include "gopla/types/point_cloud.hpp"
#include "gopla/types/pose.hpp"

namespace gopla::geometry {

// A mesh prepared for collision queries (its hierarchy is built once, then
// shared by every copy). Throws InputError on an empty mesh or bad indices.
class CollisionMesh {
 public:
  explicit CollisionMesh(const Mesh& mesh);
  ~CollisionMesh();
  CollisionMesh(const CollisionMesh&);
  CollisionMesh& operator=(const CollisionMesh&);
  CollisionMesh(CollisionMesh&&) noexcept;
  CollisionMesh& operator=(CollisionMesh&&) noexcept;

  [[nodiscard]] const Eigen::AlignedBox3d& bounds() const;  // in the mesh's own frame
  // Closed meshes also count containment (one mesh wholly inside the other) as
  // collision; FCL alone tests surfaces only.
  [[nodiscard]] bool closed() const;
  [[nodiscard]] long triangle_count() const;

  struct Impl;
  [[nodiscard]] const Impl& impl() const { return *impl_; }

 private:
  std::shared_ptr<const Impl> impl_;
};

struct MeshQuery {
  std::vector<int> ignore_instances;  // scene meshes to leave out (the support)
};

struct CloudQuery {
  double tolerance = 0.01;            // metres
  std::vector<int> ignore_instances;  // cloud points to leave out (the support)
};

class CollisionWorld {
 public:
  CollisionWorld();
  ~CollisionWorld();
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;

  // Scene meshes in the world frame, each with an instance id (need not be unique).
  void add_mesh(const CollisionMesh& mesh, const Eigen::Isometry3d& T_world_mesh, int instance_id);
  void add_mesh(const Mesh& mesh, const Eigen::Isometry3d& T_world_mesh, int instance_id);
  [[nodiscard]] std::size_t mesh_count() const;

  // The scene cloud (world frame). Points of `ignore_instances` are left out of
  // the search structure for good: much cheaper than CloudQuery's per-query
  // exclusion (the support is near every object point; measured 1.1 ms against
  // 56 ms for 80 poses x 512 points). Throws InputError on NaN/infinite points.
  void set_cloud(const PointCloud& cloud, const std::vector<int>& ignore_instances = {});
  [[nodiscard]] std::size_t cloud_size() const;  // points kept

  // One answer per pose T_world_object: does the object touch or overlap a scene mesh?
  [[nodiscard]] std::vector<bool> collides(const CollisionMesh& object,
                                           const std::vector<Eigen::Isometry3d>& T_world_object,
                                           const MeshQuery& query = {}) const;
  // Minimum distance to the scene meshes per pose; 0 when in collision;
  // +infinity when no scene mesh is left after `ignore_instances`.
  [[nodiscard]] std::vector<double> distances(const CollisionMesh& object,
                                              const std::vector<Eigen::Isometry3d>& T_world_object,
                                              const MeshQuery& query = {}) const;
  // Object surface points (object frame) against the scene cloud: a pose
  // collides when any transformed point has a kept cloud point within
  // `tolerance` (inclusive) that is not of `query.ignore_instances`.
  [[nodiscard]] std::vector<bool> cloud_collides(const Eigen::Matrix3Xf& object_points,
                                                 const std::vector<Eigen::Isometry3d>& T_world_object,
                                                 const CloudQuery& query = {}) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Placement poses (x, y, yaw on the support; z = heights[p] if given, else 0)
// as full poses T_world_object. Throws InputError on a size mismatch.
[[nodiscard]] std::vector<Eigen::Isometry3d> placement_poses(const PoseBatch& poses,
                                                             const Eigen::Isometry3d& T_world_support,
                                                             const Eigen::VectorXd* heights = nullptr);

}  // namespace gopla::geometry
