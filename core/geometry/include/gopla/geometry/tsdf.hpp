// Truncated signed distance volumes: built from a depth frame (projective
// integration, real scenes) or from closed meshes (exact distance, synthetic
// scenes), queried in batches with trilinear interpolation and its analytic
// gradient. The collision guidance of the paper (eq. 4) sits on top.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "gopla/types/image.hpp"
#include "gopla/types/mesh.hpp"
#include "gopla/types/pose.hpp"
#include "gopla/types/scene.hpp"

namespace gopla::geometry {

// A dense grid in its own "volume" frame. Sample (i, j, k) sits at
// origin + voxel_size * (i, j, k): `origin` is the first sample, not a corner,
// and the interpolated field covers [origin, origin + voxel_size * (dims - 1)].
struct TsdfGrid {
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();  // metres, volume frame
  float voxel_size = 0.01f;                          // metres
  Eigen::Vector3i dims{64, 64, 64};                  // samples along x, y, z
  float truncation = 0.03f;                          // metres; values lie in [-truncation, truncation]

  // Throws InputError for a non-positive voxel size, truncation or dimension.
  void validate() const;
  [[nodiscard]] std::size_t voxel_count() const {
    return static_cast<std::size_t>(dims.x()) * dims.y() * dims.z();
  }
  // A grid of `voxel_size` samples that covers `box` (plus `margin` on every side).
  [[nodiscard]] static TsdfGrid covering(const Eigen::AlignedBox3f& box, float voxel_size, float truncation,
                                         float margin = 0);
};

// What integrate() leaves out: the object being placed, and optionally the
// support, must not appear in the collision field.
struct IntegrateOptions {
  std::vector<int> exclude_instances;           // ids in frame.instances to skip
  const InstanceImage* exclude_mask = nullptr;  // optional: non-zero pixels are skipped
  double min_depth = 0.05, max_depth = 10.0;    // metres; other depths count as invalid
  float max_weight = 64;                        // cap of the running average (keeps it responsive)
  // Samples between `truncation` and this depth behind the observed surface
  // count as occupied (-truncation) instead of unobserved: without it, the
  // band ends in a false zero crossing one truncation behind every surface,
  // and an object pushed deeper than that reads as free. 0 = off.
  float occluded_depth = 0;  // metres
  int threads = 2;           // slabs of z processed in parallel
};

struct FromMeshesOptions {
  // Open meshes have no inside: allowed, they contribute an unsigned distance
  // shell; otherwise they are rejected (InputError).
  bool allow_open_meshes = false;
  int threads = 2;  // meshes processed in parallel by from_meshes
};

class TsdfVolume {
 public:
  // Every voxel starts unobserved: value +truncation (free), weight 0.
  explicit TsdfVolume(const TsdfGrid& grid);

  // Projective integration of one depth frame (KinectFusion-style running
  // average of the truncated distance along the camera z axis, positive in
  // front of the surface). Voxels more than `truncation` behind the observed
  // surface stay unobserved (see IntegrateOptions::occluded_depth). Skipped
  // pixels (invalid, excluded) update nothing.
  // Throws InputError when the frame's camera or depth is unusable.
  void integrate(const Frame& frame, const Eigen::Isometry3d& T_volume_camera,
                 const IntegrateOptions& options = {});

  // Signed distance of closed meshes, exact at the samples within the
  // truncation band and -truncation deeper inside; several meshes combine by
  // the minimum (exact outside them, a bound where they overlap). poses[m] is
  // T_volume_mesh. Throws InputError on an empty mesh, a pose count that differs
  // from the mesh count, an open mesh (unless allowed) or a bad grid.
  [[nodiscard]] static TsdfVolume from_meshes(const TsdfGrid& grid, const std::vector<Mesh>& meshes,
                                              const std::vector<Eigen::Isometry3f>& poses,
                                              const FromMeshesOptions& options = {});
  // Adds one mesh to the field (union with what is there).
  void add_mesh(const Mesh& mesh, const Eigen::Isometry3f& T_volume_mesh,
                const FromMeshesOptions& options = {});
  // Adds another volume (e.g. an asset's own field, built once with from_meshes
  // and reused for every scene it appears in) placed at T_volume_other: union
  // of its resampled values, clamped to this truncation, over its sampled box.
  // Much cheaper than add_mesh; resampling costs up to about half a voxel at
  // creases. `other` should have a truncation at least this volume's.
  void add_volume(const TsdfVolume& other, const Eigen::Isometry3f& T_volume_other);

  // Trilinear interpolation at `points` (volume frame, one per column). Points
  // outside the sampled box read +truncation with a zero gradient. `gradients`,
  // when given, receives the exact gradient of the trilinear interpolant
  // (metres / metre), which is discontinuous across cell faces.
  void query(const Eigen::Matrix3Xf& points, Eigen::VectorXf& values,
             Eigen::Matrix3Xf* gradients = nullptr) const;
  [[nodiscard]] float value_at(const Eigen::Vector3f& point) const;

  [[nodiscard]] const TsdfGrid& grid() const { return grid_; }
  [[nodiscard]] std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * grid_.dims.y() + j) * grid_.dims.x() + i;
  }
  [[nodiscard]] Eigen::Vector3f position(int i, int j, int k) const {
    return grid_.origin + grid_.voxel_size * Eigen::Vector3f(static_cast<float>(i), static_cast<float>(j),
                                                             static_cast<float>(k));
  }
  // Contiguous, x fastest, then y, then z (see index()).
  [[nodiscard]] const std::vector<float>& values() const { return values_; }
  [[nodiscard]] const std::vector<float>& weights() const { return weights_; }
  [[nodiscard]] std::vector<float>& values() { return values_; }
  [[nodiscard]] std::vector<float>& weights() { return weights_; }
  [[nodiscard]] std::size_t observed_count() const;  // voxels with weight > 0

 private:
  // Union (minimum) of a field over the samples lo..hi (inclusive, x fastest) into the volume.
  void merge_field(const int lo[3], const int hi[3], const std::vector<float>& field);

  TsdfGrid grid_;
  std::vector<float> values_;
  std::vector<float> weights_;
};

// The collision cost of a batch of placement poses (paper eq. 4, J_collide):
//   J(pose) = sum_i max(0, margin - sdf(T(pose) * O_i)),
// which is eq. 4's sum_i -min(TSDF, 0) for margin = 0; a small positive margin
// keeps points from grazing surfaces and gives a gradient before contact.
struct CollisionCostOptions {
  float margin = 0;  // metres
  // The volume frame relative to the support frame the poses are given in.
  Eigen::Isometry3d T_volume_support = Eigen::Isometry3d::Identity();
};

struct CollisionCost {
  Eigen::VectorXd cost;                               // one per pose
  Eigen::Matrix<double, Eigen::Dynamic, 3> gradient;  // d cost / d (x, y, yaw), support frame
  Eigen::VectorXi penetrating;                        // points with sdf < margin, per pose
};

// Poses are (x, y, yaw) on the support plane: object point O (object frame,
// resting on z = 0) lands at Rz(yaw) O + (x, y, z) in the support frame, with
// z = heights[p] when `heights` is given (size = pose count), else 0 (the same
// convention as placement_poses). The yaw derivative is that of this rotation
// about the support normal through the object's origin, tested against finite
// differences (the authors' code had it wrong, DESIGN §7).
// Throws InputError on a size mismatch.
[[nodiscard]] CollisionCost collision_cost(const TsdfVolume& volume, const PoseBatch& poses,
                                           const Eigen::Matrix3Xf& object_points,
                                           const Eigen::VectorXd* heights = nullptr,
                                           const CollisionCostOptions& options = {});

struct CollisionCostSE3 {
  Eigen::VectorXd cost;  // one per pose
  // d cost / d (t, w): translation, then a rotation vector applied about the
  // object's origin (p = exp([w]x) R O + t), both in the volume frame.
  Eigen::Matrix<double, Eigen::Dynamic, 6> gradient;
};

// The same cost for full poses T_volume_object.
[[nodiscard]] CollisionCostSE3 collision_cost(const TsdfVolume& volume,
                                              const std::vector<Eigen::Isometry3f>& T_volume_object,
                                              const Eigen::Matrix3Xf& object_points, float margin = 0);

}  // namespace gopla::geometry
