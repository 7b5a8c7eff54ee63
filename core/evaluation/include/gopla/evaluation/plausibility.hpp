// Physical plausibility (PP, docs/benchmark.md): the placed object collides
// with nothing but its receptacle -- the support, and the anchor of an `on`
// plan -- and stands over the support. Two judges, one per kind of ground
// truth, both in the caller's evaluation frame (support surface at z = 0):
//
//   MeshJudge   synthetic scenes: the exact meshes of every scene object
//               (FCL), touching allowed, overlap deeper than the contact
//               tolerance collides;
//   CloudJudge  real scenes: the sensor's cloud; any object surface point
//               within 1 cm of a cloud point that is not the support's
//               (labelled or not) collides.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "gopla/types/mesh.hpp"
#include "gopla/types/point_cloud.hpp"

namespace gopla::evaluation {

struct PlausibilityOptions {
  // Synthetic: the object's mesh is shrunk by this much (each vertex moved
  // inward along its normal) before the exact test, so that resting against
  // a neighbour is no collision but a millimetre of overlap is.
  double contact_tolerance = 0.0005;
  double cloud_tolerance = 0.01;  // real: metres (DESIGN §7)
  double sample_spacing = 0.004;  // real: object surface samples, one per spacing² of area (at least 2048)
};

struct PlausibilityCheck {
  bool plausible = false;
  bool supported = false;      // the footprint's centre over the support's extent
  std::vector<int> colliding;  // instance ids hit (0 = unlabelled cloud points), ascending
  std::string why;             // empty when plausible: "collision", "off_support" (collision first)
};

// A scene object for the mesh judge: its mesh (own frame), pose in the
// evaluation frame, instance id.
struct SceneMesh {
  int id = 0;
  Mesh mesh;
  Eigen::Isometry3d T_frame_object = Eigen::Isometry3d::Identity();
};

class MeshJudge {
 public:
  // `support_hull`: the support surface's extent (counter-clockwise polygon,
  // evaluation frame). The support itself is not among `objects`.
  MeshJudge(const std::vector<SceneMesh>& objects, std::vector<Eigen::Vector2d> support_hull,
            const PlausibilityOptions& options = {});
  ~MeshJudge();
  MeshJudge(MeshJudge&&) noexcept;
  MeshJudge& operator=(MeshJudge&&) noexcept;

  // `receptacles`: scene objects the object may touch (the anchor of an `on` plan).
  [[nodiscard]] PlausibilityCheck check(const Mesh& object, const Eigen::Isometry3d& T_frame_object,
                                        const std::vector<int>& receptacles = {}) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class CloudJudge {
 public:
  // `cloud` in the evaluation frame with instance ids; its points of
  // `support_instance` are the support (left out); NaN points are dropped.
  CloudJudge(const PointCloud& cloud, int support_instance, std::vector<Eigen::Vector2d> support_hull,
             const PlausibilityOptions& options = {});
  ~CloudJudge();
  CloudJudge(CloudJudge&&) noexcept;
  CloudJudge& operator=(CloudJudge&&) noexcept;

  [[nodiscard]] PlausibilityCheck check(const Mesh& object, const Eigen::Isometry3d& T_frame_object,
                                        const std::vector<int>& receptacles = {}) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The mesh moved inward by `distance` along its area-weighted vertex normals.
[[nodiscard]] Mesh shrunk_mesh(const Mesh& mesh, double distance);

}  // namespace gopla::evaluation
