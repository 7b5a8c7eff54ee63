// What the placement planners share around their search: the checks that make
// a request infeasible before any search, the ranked candidate list, and the
// exact validation that picks the returned pose.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "gopla/kernel/param_binding.hpp"
#include "gopla/placement/hypotheses.hpp"
#include "gopla/placement/pose_validation.hpp"
#include "gopla/stages/cost_set.hpp"
#include "gopla/stages/cost_term.hpp"
#include "gopla/types/placement.hpp"

namespace gopla::placement {

// The parameter groups below are declared once here; a planner include()s
// the ones it has into its own ParamBindings (gopla/kernel/param_binding.hpp).

// The exact check's parameters (tolerance, exact_check, max_checked, keep,
// on_unsatisfiable), as every searching planner declares and reads them.
struct CheckParams {
  ValidationOptions validation;
  int keep = 10;
  bool exact_check = true;  // false: the best-ranked candidate is chosen unchecked (the paper's planner)
  bool satisfying_search = true;  // search_where_plans_hold after the rounds (satisfying_search_spec)
};
[[nodiscard]] const ParamBindings<CheckParams>& check_params();

// `satisfying_search`, declared by the planners that search after their
// rounds (sampling, diffusion), not by every planner with the check.
[[nodiscard]] ParamSpec satisfying_search_spec();

// The NLopt refinement's parameters (optimizer, max_evaluations).
[[nodiscard]] const ParamBindings<RefineOptions>& refinement_params();

// The parameters of the planners that draw from the coarse map: the draw
// (hypotheses, sharpness, jitter), the check's (above), then seed.
struct DrawingParams {
  HypothesisOptions hypotheses;
  CheckParams check;
};
[[nodiscard]] const ParamBindings<DrawingParams>& drawing_params();

// A placement that cannot start: "object_too_large" when the object's
// footprint fits the support's extent (or the `on` anchor's top) in no
// orientation: its narrow side wider than the room's narrow side, or its long
// side longer than the room's diagonal.
[[nodiscard]] std::optional<Placement> infeasible_before_search(const PlannerInputs& in);

// Candidates in the order of `poses` (the baselines keep their draw order),
// each with the configured cost terms' values, for the report only (zeros
// without cost terms).
[[nodiscard]] std::vector<Candidate> candidates_in_draw_order(const PoseBatch& poses, CostSet& costs);

// The indices of `total` from the lowest cost to the highest, ties in their
// order, non-finite totals last.
[[nodiscard]] std::vector<Eigen::Index> cost_order(const Eigen::ArrayXd& total);

// Candidates (x, y, yaw, total cost, breakdown) sorted by total cost, best first;
// `costs` must have last evaluated exactly `poses`, with `total`.
[[nodiscard]] std::vector<Candidate> ranked_candidates(const PoseBatch& poses, const Eigen::ArrayXd& total,
                                                       const CostSet& costs);

// A planner's round: appends `drawn` to `pool`, evaluates the whole pool in
// one batch (totals and breakdowns of every candidate so far) and returns it
// ranked, best first. Without cost terms the totals are zeros and the drawing
// order stays.
[[nodiscard]] std::vector<Candidate> pool_and_rank(PoseBatch& pool, const PoseBatch& drawn, CostSet& costs);

// Refines the `count` best poses of `poses` (by the cost set's total) in place
// with NLopt (refine_poses), x and y bounded by the support's extent grown by
// `margin` (unbounded without a known extent).
void refine_best(PoseBatch& poses, CostSet& costs, const PlannerInputs& in, int count, RefineOptions options,
                 double margin);

// Validates best first (choose_first_valid) and trims the list to `keep`,
// keeping the chosen candidate in it. Without `exact_check` the first
// candidate is chosen unchecked (choose_unchecked).
// `judge`: the caller's PlanJudge of `in` (its plans, object and detections),
// when it has one; else one is made here.
void finish_placement(Placement& placement, const PlannerInputs& in, const ValidationOptions& options,
                      int keep, bool exact_check = true, const PlanJudge* judge = nullptr);

// Whether a planner's next round (more hypotheses, pooled with these) can
// still improve `placement`: nothing free was found, or -- with the exact
// check preferring poses where every plan holds -- the chosen pose misses a
// plan (Placement::unsatisfied, or the answer "unsatisfiable").
[[nodiscard]] bool another_round_may_help(const Placement& placement, const CheckParams& check);

// The chosen pose's preference_rank (pose_validation.hpp: 0 best), with the
// share of seen support it was chosen with; the largest int without one.
[[nodiscard]] int choice_rank(const Placement& placement, const PlanJudge& judge,
                              const ValidationOptions& options);

// After a planner's rounds, while another round may still help (above) or
// the chosen pose is not the best kind (choice_rank above 0: its plans hold
// only at their edge, or the camera did not see the table under it), and
// `satisfying_search` is on: the grid's poses where every plan holds
// (satisfying_poses) join `pool`, the rounds' poses, and the pooled
// candidates are validated again (finish_placement). The new choice is kept
// unless it ranks worse; nothing changes when the grid has no such pose.
void search_where_plans_hold(Placement& placement, PoseBatch& pool, const PlannerInputs& in, CostSet& costs,
                             const CheckParams& check);

// Makes candidate `index` the chosen pose without any collision or support
// check: z its resting height (resting_heights: the plane, or the top of the
// `on` anchor under it), T_support_object, T_camera_object from the
// detections' scene (identity without one). `feasible` is set: a pose is
// returned. With no candidate (or `index` out of range): "no_free_space".
void choose_unchecked(Placement& placement, const PlannerInputs& in, std::size_t index = 0);

}  // namespace gopla::placement
