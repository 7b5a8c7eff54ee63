// The exact check of a chosen pose (DESIGN §7): the object's surface, densely
// sampled, against the scene cloud with a 1 cm tolerance, the support surface
// left out; and the object's footprint inside the support's extent.
#pragma once

#include <memory>
#include <vector>

#include "gopla/types/detections.hpp"
#include "gopla/types/mesh.hpp"
#include "gopla/types/placement.hpp"
#include "gopla/types/plans.hpp"
#include "gopla/types/scene.hpp"

namespace gopla::placement {

class PlanJudge;

struct ValidationOptions {
  double tolerance = 0.01;             // metres: any object point this close to a scene point collides
  double support_clearance = 0.01;     // metres: scene points this low above the plane are the support
  Eigen::Index object_samples = 2048;  // at least; more on large objects (one per (tolerance/2)^2 of surface)
  bool require_on_support = true;      // the footprint's corners inside the support's extent
  // The space under every observed point is taken (OccupiedColumns), not
  // only within `tolerance` of the points: what rests on the table is solid
  // down to it, seen or not, so a thin object cannot slip under a cover or a
  // screen pass through a headset. On since the planners search a grid
  // where nothing near the plans is free: syn-hard PP 93.2 -> 96.4 (learned)
  // and 91.6 -> 94.8 (offline) on the test seeds, SR level (docs/results.md).
  bool occupied_columns = true;
  // How far behind an observed object surface (camera depth, m) the object
  // is taken to be solid (OccludedSpace): its unseen back half, as the TSDF
  // collision cost assumes it. 0: only within `tolerance` of the points.
  double occluded_depth = 0;
  int max_checked = 1000;  // candidates checked, best first
  // A chosen pose where some plan does not hold: still returned, the plans
  // named in Placement::unsatisfied (false), or the infeasible answer
  // "unsatisfiable" with that pose as the best partial one (true).
  bool unsatisfied_is_infeasible = false;
  // Among the free candidates, the best-ranked one where every plan holds on
  // the perceived footprints (PlanJudge), else the best-ranked free one
  // (true); or the best-ranked free one regardless of the plans (false).
  bool prefer_satisfying = true;
  // Preferring: first a free candidate where every plan holds with this much
  // to spare (PlanJudge::all_hold_with_margin), then one where they just hold.
  double gap_margin = 0.02;       // m
  double angle_margin_deg = 5.0;  // degrees
  // Within each of those tiers, first a pose whose footprint lies over
  // support that the camera saw, for at least this share of its 1 cm cells
  // (PoseValidator::seen_share): what the camera could not see may hide a
  // low object, a plate behind a candle. 0: seen or not.
  double seen_share = 0.75;
};

class PoseValidator {
 public:
  PoseValidator(const Scene& scene, const ObjectModel& object, const Detections& detections,
                const Plans* plans, const ValidationOptions& options = {});
  ~PoseValidator();
  PoseValidator(PoseValidator&&) noexcept;
  PoseValidator& operator=(PoseValidator&&) noexcept;

  // Why each pose fails, or an empty string when it passes: "collision",
  // "off_support". `z` is the resting height (resting_heights).
  [[nodiscard]] std::vector<std::string> check(const std::vector<Pose2>& poses,
                                               const std::vector<double>& z) const;

  // The share of the object's footprint at `pose` (its 1 cm cells) in which
  // the camera saw the support plane itself: 1 in the open, less where a
  // nearer object hid the table (or the footprint leaves the image). 1
  // when the camera saw no plane point at all: nothing to prefer.
  [[nodiscard]] double seen_share(const Pose2& pose) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// How the exact check prefers a free pose (0 best): 2 x its tier (every
// plan holding with the margins 0, just holding 1, not 2; 0 without a
// `judge`) plus 1 when it lies over less seen support than
// `options.seen_share` (`seen_share` negative: not measured, taken as seen).
[[nodiscard]] int preference_rank(const Pose2& pose, double z, double seen_share, const PlanJudge* judge,
                                  const ValidationOptions& options);

// Validates the candidates of `placement` best first and makes the first that
// passes the chosen pose (T_CO, T_SO, z) -- with prefer_satisfying, the first
// that passes and satisfies every plan, when one does; when none passes,
// leaves it infeasible with reason "no_free_space" and a note counting the
// failures. `judge`: the caller's judge of these plans, object and
// detections, when it has one (finish_placement); else one is made here.
void choose_first_valid(Placement& placement, const Scene& scene, const ObjectModel& object,
                        const Detections& detections, const Plans* plans,
                        const ValidationOptions& options = {}, const PlanJudge* judge = nullptr);

}  // namespace gopla::placement
