// The planners' last resort, after their rounds: when no drawn candidate is
// free where every plan holds, the poses of a grid over the region the plans
// allow (PlanJudge::reachable_region), every orientation of a few, kept where
// every plan holds on the perceived footprints and ranked by the planner's
// own costs. The exact check then takes the best free one. The rounds sample
// where the affordance is high, which in clutter is where the objects are;
// the grid reaches the free corner between them that a person would use.
#pragma once

#include "gopla/placement/plan_judge.hpp"
#include "gopla/stages/cost_set.hpp"
#include "gopla/stages/cost_term.hpp"
#include "gopla/types/pose.hpp"

namespace gopla::placement {

struct SatisfyingSearchOptions {
  double step = 0.02;    // m between grid positions
  int orientations = 8;  // yaws per position, evenly spaced from the hint
  int max_poses = 400;   // the lowest-cost ones kept
};

// Grid poses where every plan holds per `judge` (resting heights from the
// detections and plans), inside the support's extent when it is known; the
// `max_poses` of lowest total cost first when `costs` has terms, else in grid
// order. Empty when the judge is inactive or nothing holds.
[[nodiscard]] PoseBatch satisfying_poses(const PlanJudge& judge, const PlannerInputs& in, double yaw_hint,
                                         CostSet& costs, const SatisfyingSearchOptions& options = {});

// Grid poses over the whole support's extent, plans or not, the `max_poses`
// of lowest total cost first: where to look when nothing near the plans is
// free. Empty without a known support extent.
[[nodiscard]] PoseBatch support_grid_poses(const PlannerInputs& in, double yaw_hint, CostSet& costs,
                                           const SatisfyingSearchOptions& options = {});

}  // namespace gopla::placement
