// What the placement planners share around their search: the checks that make
// a request infeasible before any search, the ranked candidate list, and the
// exact validation that picks the returned pose.
#pragma once

#include <optional>
#include <string>

#include "gopla/kernel/param.hpp"
#include "gopla/plugins/hypotheses.hpp"
#include "gopla/plugins/pose_validation.hpp"
#include "gopla/stages/cost_set.hpp"
#include "gopla/stages/cost_term.hpp"
#include "gopla/types/placement.hpp"

namespace gopla::plugins {

// The parameters both bundled planners have: the draw (hypotheses,
// sharpness, jitter, seed), the exact check (tolerance, max_checked) and keep.
[[nodiscard]] PluginDescriptor with_drawing_params(PluginDescriptor descriptor);

struct DrawingParams {
  HypothesisOptions hypotheses;
  ValidationOptions validation;
  int keep = 10;
};
[[nodiscard]] DrawingParams drawing_params(const Params& params);

// A placement that cannot start: "object_too_large" when the object's
// footprint fits the support's extent (or the `on` anchor's top) in no
// orientation: its narrow side wider than the room's narrow side, or its long
// side longer than the room's diagonal.
[[nodiscard]] std::optional<Placement> infeasible_before_search(const PlannerInputs& in);

// Candidates (x, y, yaw, total cost, breakdown) sorted by total cost, best first;
// `costs` must have last evaluated exactly `poses`, with `total`.
[[nodiscard]] std::vector<Candidate> ranked_candidates(const PoseBatch& poses, const Eigen::ArrayXd& total,
                                                       const CostSet& costs);

// Validates best first (choose_first_valid) and trims the list to `keep`,
// keeping the chosen candidate in it.
void finish_placement(Placement& placement, const PlannerInputs& in, const ValidationOptions& options,
                      int keep);

}  // namespace gopla::plugins
