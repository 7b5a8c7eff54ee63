// Whether the plans hold for a pose, judged on what the pipeline perceived:
// the anchors' footprints from the detections' scene (instance ids =
// detection ids) against the object's footprint at the pose, with the one
// definition of the relations (gopla/geometry/plan_check.hpp). The planners
// use it to prefer a free candidate where every plan holds, and to name the
// plans the chosen pose misses (Placement::unsatisfied).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "gopla/geometry/footprint.hpp"
#include "gopla/geometry/plan_check.hpp"
#include "gopla/types/detections.hpp"
#include "gopla/types/mesh.hpp"
#include "gopla/types/placement.hpp"
#include "gopla/types/plans.hpp"

namespace gopla::placement {

class PlanJudge {
 public:
  // Nothing to judge (active() false) without plans, without a scene with a
  // support, or when no plan's anchor has points in the scene.
  PlanJudge(const Detections& detections, const Plans* plans, const ObjectModel& object,
            const geometry::PlanCheckOptions& options = {});

  [[nodiscard]] bool active() const { return !anchors_.empty(); }

  // The plans that do not hold with the object at `pose`, resting at `z`
  // (plans whose anchor has no points are not judged).
  [[nodiscard]] std::vector<geometry::PlanCheck> failed(const Pose2& pose, double z) const;

  [[nodiscard]] bool all_hold(const Pose2& pose, double z) const { return failed(pose, z).empty(); }

  // Whether every plan holds with room to spare: each direction at least
  // `angle_deg` inside its sector and each gap `gap` short of the largest.
  // What the pipeline perceived is off by millimetres and degrees (noisy
  // edges widen a footprint, the hidden back moves its centre): a pose at the
  // edge of a plan holds on the perceived footprints and misses on the true
  // ones.
  [[nodiscard]] bool all_hold_with_margin(const Pose2& pose, double z, double gap, double angle_deg) const;

  // A box (support frame) holding every object position where all the plans
  // can hold: each anchor's bounds grown by the largest gap and the object's
  // reach (an `on` anchor's bounds alone), intersected. nullopt when the
  // judge is inactive or the boxes do not meet.
  [[nodiscard]] std::optional<Eigen::AlignedBox2d> reachable_region() const;

 private:
  // The object's footprint at `pose`, resting at `z`; nullopt for a non-finite pose.
  [[nodiscard]] std::optional<geometry::Footprint> object_footprint(const Pose2& pose, double z) const;

  std::vector<Plan> plans_;
  std::map<int, geometry::Footprint> anchors_;
  // The object's footprint hull in its own frame, at its lowest and highest
  // z: a yaw and a translation move it, so the footprint at a pose needs
  // these few points, not the whole mesh.
  Eigen::Matrix3Xd outline_;
  geometry::PlanCheckOptions options_;
};

}  // namespace gopla::placement
