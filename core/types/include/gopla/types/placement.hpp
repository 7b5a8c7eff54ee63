// The planner's answer: ranked candidate poses with their cost breakdown.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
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
struct ChosenPose {
  Pose2 pose;
  double z = 0;       // height of the object's frame above the support plane
  int candidate = 0;  // index into Placement::candidates
  Eigen::Matrix4d T_camera_object = Eigen::Matrix4d::Identity();
  Eigen::Matrix4d T_support_object = Eigen::Matrix4d::Identity();
};

struct Placement {
  std::vector<Candidate> candidates;  // best first
  bool feasible = false;              // `chosen` is set (exact check passed, if run)
  std::string reason;                 // machine-readable, when infeasible ("no_free_space", ...)
  std::string note;                   // why not, in words, when infeasible
  std::optional<ChosenPose> chosen;
  Eigen::Matrix4d T_camera_support = Eigen::Matrix4d::Identity();
  std::vector<CostTermStats> cost_stats;

  [[nodiscard]] const Candidate* best() const { return candidates.empty() ? nullptr : &candidates.front(); }
};

void gopla_payload_to_json(const Placement& placement, nlohmann::json& out);

GOPLA_PAYLOAD_TYPE(Placement, "gopla.Placement");

}  // namespace gopla
