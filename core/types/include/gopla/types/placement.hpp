// The planner's answer: ranked candidate poses with their cost breakdown.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json_fwd.hpp>

#include "gopla/kernel/payload.hpp"
#include "gopla/types/pose.hpp"

namespace gopla {

struct Candidate {
  Pose2 pose;
  double cost = 0;                                        // weighted total
  std::vector<std::pair<std::string, double>> breakdown;  // cost id -> weighted cost
};

// Statistics of one cost term over a run.
struct CostTermStats {
  std::string id, plugin;
  double weight = 1;
  bool enabled = true;
  long evaluations = 0;  // calls
  long poses = 0;        // poses evaluated
  double milliseconds = 0;
  double min = 0, max = 0, mean = 0;  // weighted cost per pose
};

// The pose returned: the best candidate that passed the exact collision check
// (or, for planners run without it -- exact_check: false, box_sampler -- the best-ranked one).
//
// Two descriptions of one placement (docs/data-formats.md, "Frames"):
// - `pose` and `z` are the planner's variables: where the centre of the
//   object's footprint (the model frame's origin, ObjectModel) goes on the
//   support plane, its heading, and the height of the surface it rests on;
// - the matrices are the pose of the *mesh file's own frame* (for a category,
//   the frame of `gopla mesh export CATEGORY`): applying T_camera_object to
//   the file's vertices as they are puts the object where it was placed.
// Build it with make_chosen_pose so that the two agree.
struct ChosenPose {
  Pose2 pose;
  double z =
      0;  // height of the surface under the object above the support plane (0, or an `on` anchor's top)
  int candidate = 0;                                               // index into Placement::candidates
  Eigen::Matrix4d T_camera_object = Eigen::Matrix4d::Identity();   // file frame -> camera optical frame
  Eigen::Matrix4d T_support_object = Eigen::Matrix4d::Identity();  // file frame -> support frame
  double resting_offset = 0;  // height of the file frame's origin above the surface under the object
  // The share of the footprint over support that the camera saw (the exact
  // check's PoseValidator::seen_share); negative: not measured.
  double seen_support = -1;
};

// T_support_model of a placement: the model frame at (x, y, yaw), its base at
// height z above the support plane.
[[nodiscard]] Eigen::Isometry3d support_T_object(const Pose2& pose, double z);

// The chosen pose of the model frame at `pose`, resting at height `z` above
// the support plane, for an object whose file frame is T_model_file in its
// model frame (ObjectModel::T_model_file).
[[nodiscard]] ChosenPose make_chosen_pose(const Pose2& pose, double z, int candidate,
                                          const Eigen::Matrix4d& T_camera_support,
                                          const Eigen::Isometry3d& T_model_file);

// A 4x4 matrix as 4 rows of 4 (DESIGN §5).
[[nodiscard]] nlohmann::json matrix_json(const Eigen::Matrix4d& m);

// A rigid transform's translation [x, y, z] and rotation as a unit quaternion
// [x, y, z, w] (ROS order), for the pose objects of result JSON.
[[nodiscard]] nlohmann::json position_json(const Eigen::Matrix4d& T);
[[nodiscard]] nlohmann::json quaternion_json(const Eigen::Matrix4d& T);

// {"frame", "T_CO", "position", "quaternion" (x, y, z, w), "support_frame",
// "T_SO", "resting_offset", "x", "y", "yaw", "z", "candidate"}: the pose
// object of the result JSON (DESIGN §5, docs/data-formats.md).
[[nodiscard]] nlohmann::json chosen_pose_json(const ChosenPose& chosen);

struct Placement {
  std::vector<Candidate> candidates;  // best first
  bool feasible = false;              // `chosen` is set (exact check passed, if run)
  std::string reason;                 // machine-readable, when infeasible ("no_free_space", ...)
  std::string note;                   // why not, in words, when infeasible
  std::optional<ChosenPose> chosen;
  // The plans the chosen pose does not satisfy (the benchmark's definition,
  // gopla/geometry/plan_check.hpp), in words; empty when every plan holds.
  std::vector<std::string> unsatisfied;
  Eigen::Matrix4d T_camera_support = Eigen::Matrix4d::Identity();
  std::vector<CostTermStats> cost_stats;

  [[nodiscard]] const Candidate* best() const { return candidates.empty() ? nullptr : &candidates.front(); }
};

void gopla_payload_to_json(const Placement& placement, nlohmann::json& out);

GOPLA_PAYLOAD_TYPE(Placement, "gopla.Placement");

}  // namespace gopla
