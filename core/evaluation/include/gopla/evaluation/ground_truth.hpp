// Judging a placed pose against a case's ground truth (PA, PP, SR of
// docs/benchmark.md) in the case's evaluation frame:
//   synthetic -- the layout's table frame turned to the camera's heading (the
//                viewer frame the labels were measured in), exact meshes;
//   real      -- the support frame fitted to the table's labelled points,
//                the sensor's cloud.
#pragma once

#include <map>
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "gopla/evaluation/bench_case.hpp"
#include "gopla/evaluation/metrics.hpp"
#include "gopla/evaluation/plausibility.hpp"
#include "gopla/types/scene.hpp"

namespace gopla::evaluation {

struct Verdict {
  std::vector<PlanCheck> plans;
  bool accurate = false;  // PA: every plan holds
  PlausibilityCheck plausibility;
  [[nodiscard]] bool plausible() const { return plausibility.plausible; }  // PP
  [[nodiscard]] bool success() const { return accurate && plausible(); }   // SR
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();  // x, y, yaw of the placed object in the evaluation frame
};

struct JudgeOptions {
  AccuracyOptions accuracy;
  PlausibilityOptions plausibility;
};

class GroundTruth {
 public:
  // A synthetic scene: `layout` is the scene shown, without the object.
  static GroundTruth from_layout(const geometry::Layout& layout, const JudgeOptions& options = {});
  // A real scene (support fitted, instance ids; the support's points are its instance).
  static GroundTruth from_scene(const Scene& scene, const JudgeOptions& options = {});
  // The case's own: from_layout of its layout, else from_scene of its scene (read with its class names).
  static GroundTruth for_case(const BenchCase& bench_case, const JudgeOptions& options = {});

  ~GroundTruth();
  GroundTruth(GroundTruth&&) noexcept;
  GroundTruth& operator=(GroundTruth&&) noexcept;

  [[nodiscard]] const Eigen::Isometry3d& T_frame_camera() const;
  // The anchor's footprint in the evaluation frame; null when the scene has no such instance.
  [[nodiscard]] const geometry::Footprint* footprint(int id) const;
  [[nodiscard]] const std::vector<Eigen::Vector2d>& support_hull() const;
  // The labelled objects, per cloud point: the instance id, 0 for the
  // support and unlabelled points (a real frame's labels, a generated
  // scene's instance masks; empty for a layout without its scene folder).
  [[nodiscard]] const std::vector<int>& object_labels() const;
  // The class names of the labelled objects (id -> class); empty with no labels.
  [[nodiscard]] const std::map<int, std::string>& object_classes() const;

  // The verdict for `object` placed at T_camera_object. A plan whose anchor
  // is not in the scene fails with why = "anchor_missing".
  [[nodiscard]] Verdict judge(const Mesh& object, const Eigen::Matrix4d& T_camera_object,
                              const std::vector<Plan>& plans) const;

 private:
  GroundTruth();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gopla::evaluation
