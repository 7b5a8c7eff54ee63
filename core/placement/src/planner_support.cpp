#include "gopla/placement/planner_support.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <sstream>

#include "gopla/geometry/plan_check.hpp"
#include "gopla/placement/object_source.hpp"
#include "gopla/placement/placement_geometry.hpp"
#include "gopla/placement/plan_judge.hpp"
#include "gopla/placement/satisfying_search.hpp"
#include "gopla/types/resting_height.hpp"

namespace gopla::placement {

const ParamBindings<CheckParams>& check_params() {
  using O = CheckParams;
  static const auto bindings =
      ParamBindings<O>()
          .bind_with<double>(ParamSpec::real("tolerance")
                                 .def(0.01)
                                 .range(0.0, 0.1)
                                 .describe("exact check: object points this close to the scene collide (m)"),
                             [](O& o, double v) { o.validation.tolerance = v; })
          .bind(&O::exact_check,
                ParamSpec::boolean("exact_check")
                    .def(true)
                    .describe("validate candidates best first with the exact check; false: the best-ranked "
                              "candidate is chosen unchecked (the paper's planner has no such check)"))
          .bind_with<bool>(ParamSpec::boolean("occupied_columns")
                               .def(true)
                               .describe("exact check: the space under every observed point is taken (what "
                                         "rests on the table is solid down to it); false: only within the "
                                         "tolerance of the points"),
                           [](O& o, bool v) { o.validation.occupied_columns = v; })
          .bind_with<double>(ParamSpec::real("occluded_depth")
                                 .def(0.0)
                                 .range(0.0, 1.0)
                                 .describe("exact check: how far behind an observed object surface (camera "
                                           "depth, m) is taken as solid, its unseen back; 0: only within the "
                                           "tolerance of the points"),
                             [](O& o, double v) { o.validation.occluded_depth = v; })
          .bind_with<int>(ParamSpec::integer("max_checked")
                              .def(1000)
                              .range(1, 100000)
                              .describe("candidates checked exactly, best first"),
                          [](O& o, int v) { o.validation.max_checked = v; })
          .bind(&O::keep, ParamSpec::integer("keep").def(10).range(1, 100000).describe("candidates reported"))
          .bind_with<std::string>(
              ParamSpec::enumeration("on_unsatisfiable", {"best_effort", "infeasible"})
                  .def("best_effort")
                  .describe("when the chosen pose does not satisfy every plan (relation sector +-45 deg, gap "
                            "<= 0.20 m, `on` over the top): best_effort returns it and names the plans in "
                            "`unsatisfied`; infeasible answers `unsatisfiable`, that pose kept as the best "
                            "partial one"),
              [](O& o, const std::string& v) { o.validation.unsatisfied_is_infeasible = v == "infeasible"; })
          .bind_with<double>(
              ParamSpec::real("margin_gap")
                  .def(0.02)
                  .range(0.0, 0.2)
                  .describe("preferring plans that hold: first a pose whose gaps are this much "
                            "under the largest (m), then one where they just hold"),
              [](O& o, double v) { o.validation.gap_margin = v; })
          .bind_with<double>(ParamSpec::real("margin_angle")
                                 .def(5.0)
                                 .range(0.0, 45.0)
                                 .describe("preferring plans that hold: first a pose whose directions are "
                                           "this many degrees inside their sector, then one where they just "
                                           "hold"),
                             [](O& o, double v) { o.validation.angle_margin_deg = v; })
          .bind_with<double>(ParamSpec::real("seen_share")
                                 .def(0.75)
                                 .range(0.0, 1.0)
                                 .describe("exact check: within each preference, first a pose whose "
                                           "footprint lies over support the camera saw for at least this "
                                           "share of its 1 cm cells (what it did not see may hide a low "
                                           "object); 0: seen or not"),
                             [](O& o, double v) { o.validation.seen_share = v; })
          .bind_with<bool>(
              ParamSpec::boolean("prefer_satisfying")
                  .def(true)
                  .describe("exact check: the best-ranked free candidate where every plan holds on "
                            "the perceived footprints, else the best-ranked free one; false: the "
                            "best-ranked free one"),
              [](O& o, bool v) { o.validation.prefer_satisfying = v; });
  return bindings;
}

ParamSpec satisfying_search_spec() {
  return ParamSpec::boolean("satisfying_search")
      .def(true)
      .describe(
          "exact check preferring plans that hold: when the rounds find no free pose where every plan "
          "holds, also try a grid over the region the plans allow (2 cm, 8 yaws), ranked by the costs");
}

const ParamBindings<RefineOptions>& refinement_params() {
  using O = RefineOptions;
  static const auto bindings =
      ParamBindings<O>()
          .bind(&O::algorithm,
                ParamSpec::enumeration("optimizer", {"lbfgs", "mma", "slsqp", "bobyqa", "sbplx"})
                    .def(std::string("lbfgs"))
                    .describe("NLopt algorithm of the refinement"))
          .bind(&O::max_evaluations,
                ParamSpec::integer("max_evaluations")
                    .def(40)
                    .range(0, 100000)
                    .describe("cost evaluations of the refinement (each one batch of the refined poses)"));
  return bindings;
}

namespace {

// The draw's own parameters, in front of the check's in drawing_params().
const ParamBindings<HypothesisOptions>& draw_params() {
  using O = HypothesisOptions;
  static const auto bindings =
      ParamBindings<O>()
          .bind(&O::count,
                ParamSpec::integer("hypotheses").def(80).range(1, 100000).describe("poses drawn (paper: 80)"))
          .bind(&O::sharpness,
                ParamSpec::real("sharpness")
                    .def(2.0)
                    .range(0.0, 50.0)
                    .describe("hypotheses drawn with probability ∝ activation^sharpness (the coarse map)"))
          .bind(&O::jitter, ParamSpec::real("jitter").def(0.01).range(0.0, 1.0).describe(
                                "spread around the drawn point (m)"));
  return bindings;
}

}  // namespace

const ParamBindings<DrawingParams>& drawing_params() {
  using O = DrawingParams;
  static const auto bindings =
      ParamBindings<O>()
          .include(&O::hypotheses, draw_params())
          .include(&O::check, check_params())
          .bind_with<int>(
              ParamSpec::integer("seed").def(0).range(0, 1 << 30).describe("seed of the hypotheses"),
              [](O& o, int v) { o.hypotheses.seed = static_cast<std::uint64_t>(v); });
  return bindings;
}

std::optional<Placement> infeasible_before_search(const PlannerInputs& in) {
  const Eigen::Vector3f size = object_model_for(in.request)->size();
  const double object_side = std::min(size.x(), size.y());
  Eigen::Vector2d room = in.detections.support_max - in.detections.support_min;
  std::string what = "the support surface";
  if (in.plans != nullptr) {
    for (const Plan& p : in.plans->items) {
      const Detection* a = p.relation == Relation::On ? in.detections.find(p.anchor_id) : nullptr;
      if (a != nullptr) {
        room = a->size.head<2>();
        what = "the top of " + std::to_string(a->id) + " " + a->class_name;
        break;
      }
    }
  }
  // Too large when the object's narrow side exceeds the room's narrow side, or
  // its long side the room's diagonal: it fits in no orientation.
  const double object_long = std::max(size.x(), size.y());
  if ((room.array() <= 0).any() || (object_side <= room.minCoeff() && object_long <= room.norm()))
    return std::nullopt;
  Placement placement;
  placement.reason = "object_too_large";
  std::ostringstream note;
  note.precision(3);
  note << "the object (" << size.x() << " x " << size.y() << " m) is larger than " << what << " (" << room.x()
       << " x " << room.y() << " m)";
  placement.note = note.str();
  if (in.detections.scene != nullptr)
    placement.T_camera_support = in.detections.scene->support.T_camera_support.matrix();
  return placement;
}

std::vector<Candidate> candidates_in_draw_order(const PoseBatch& poses, CostSet& costs) {
  Eigen::ArrayXd report_costs;
  costs.evaluate(poses, report_costs);
  std::vector<Candidate> out;
  out.reserve(static_cast<std::size_t>(poses.size()));
  for (Eigen::Index i = 0; i < poses.size(); ++i)
    out.push_back({poses.at(i), report_costs(i), costs.breakdown(i)});
  return out;
}

std::vector<Eigen::Index> cost_order(const Eigen::ArrayXd& total) {
  std::vector<Eigen::Index> order(static_cast<std::size_t>(total.size()));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) {
    const double ta = std::isfinite(total(a)) ? total(a) : std::numeric_limits<double>::infinity();
    const double tb = std::isfinite(total(b)) ? total(b) : std::numeric_limits<double>::infinity();
    return ta < tb;
  });
  return order;
}

std::vector<Candidate> ranked_candidates(const PoseBatch& poses, const Eigen::ArrayXd& total,
                                         const CostSet& costs) {
  const std::vector<Eigen::Index> order = cost_order(total);
  std::vector<Candidate> out;
  out.reserve(order.size());
  for (const Eigen::Index i : order) out.push_back({poses.at(i), total(i), costs.breakdown(i)});
  return out;
}

namespace {

// `poses` evaluated by `costs` and ranked, best first.
std::vector<Candidate> rank_by_cost(const PoseBatch& poses, CostSet& costs) {
  Eigen::ArrayXd total;
  costs.evaluate(poses, total);
  return ranked_candidates(poses, total, costs);
}

void append_poses(PoseBatch& pool, const PoseBatch& more) {
  PoseBatch merged;
  merged.poses.resize(pool.size() + more.size(), 3);
  merged.poses << pool.poses, more.poses;
  pool = std::move(merged);
}

}  // namespace

std::vector<Candidate> pool_and_rank(PoseBatch& pool, const PoseBatch& drawn, CostSet& costs) {
  append_poses(pool, drawn);
  return rank_by_cost(pool, costs);
}

void refine_best(PoseBatch& poses, CostSet& costs, const PlannerInputs& in, int count, RefineOptions options,
                 double margin) {
  Eigen::ArrayXd total;
  costs.evaluate(poses, total);
  const int n = static_cast<int>(poses.size());
  const int r = std::min(count, n);
  if (r <= 0 || options.max_evaluations <= 0) return;
  std::vector<Eigen::Index> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](Eigen::Index a, Eigen::Index b) { return total(a) < total(b); });
  PoseBatch best;
  best.poses.resize(r, 3);
  for (int k = 0; k < r; ++k) best.poses.row(k) = poses.poses.row(order[static_cast<std::size_t>(k)]);
  options.lower = in.detections.support_min.array() - margin;
  options.upper = in.detections.support_max.array() + margin;
  if (!((options.upper - options.lower).array() > 0).all()) {
    options.lower = Eigen::Vector2d::Constant(-10);
    options.upper = Eigen::Vector2d::Constant(10);
  }
  Eigen::ArrayXd refined_total;
  refine_poses(best, costs, options, refined_total);
  for (int k = 0; k < r; ++k) poses.poses.row(order[static_cast<std::size_t>(k)]) = best.poses.row(k);
}

namespace {

std::string plan_text(const Plan& plan) {
  return std::string(to_string(plan.relation)) + " " +
         (plan.anchor_class.empty() ? std::string("#") : plan.anchor_class + " #") +
         std::to_string(plan.anchor_id);
}

// The chosen pose judged against every plan; the ones that do not hold, in words.
std::vector<std::string> unsatisfied_plans(const Placement& placement, const PlanJudge& judge) {
  std::vector<std::string> out;
  if (!placement.chosen) return out;
  for (const geometry::PlanCheck& check : judge.failed(placement.chosen->pose, placement.chosen->z)) {
    std::ostringstream why;
    why.precision(2);
    why << std::fixed << plan_text(check.plan) << ": ";
    if (check.why == "direction") {
      why << check.angle_error_deg << " deg off its direction (at most 45)";
    } else if (check.why == "gap") {
      why << check.gap << " m from it (at most 0.20)";
    } else if (check.why == "not_over_anchor") {
      why << "not over it";
    } else {
      why << "not resting on its top";
    }
    out.push_back(why.str());
  }
  return out;
}

}  // namespace

void finish_placement(Placement& placement, const PlannerInputs& in, const ValidationOptions& options,
                      int keep, bool exact_check, const PlanJudge* judge) {
  // Held, not a reference to *object_model_for(): a model loaded for this
  // call (no request.object_model) lives only as long as its pointer.
  const std::shared_ptr<const ObjectModel> model = object_model_for(in.request);
  // One judge for the choice and for naming what the chosen pose misses:
  // its anchors' footprints are a pass over the scene cloud.
  std::optional<PlanJudge> own_judge;
  const auto judge_needed = [&]() -> const PlanJudge& {
    if (judge == nullptr) judge = &own_judge.emplace(in.detections, in.plans, *model);
    return *judge;
  };
  if (exact_check) {
    const Scene& scene = scene_of(in.detections, "the pose validation");
    choose_first_valid(placement, scene, *model, in.detections, in.plans, options,
                       options.prefer_satisfying ? &judge_needed() : nullptr);
  } else {
    choose_unchecked(placement, in, 0);
  }
  const auto limit = static_cast<std::size_t>(std::max(keep, 1));
  if (placement.chosen && static_cast<std::size_t>(placement.chosen->candidate) >= limit) {
    // Keep the chosen one visible: it replaces the last kept candidate.
    const auto c = static_cast<std::size_t>(placement.chosen->candidate);
    placement.candidates[limit - 1] = placement.candidates[c];
    placement.chosen->candidate = static_cast<int>(limit - 1);
  }
  if (placement.candidates.size() > limit) placement.candidates.resize(limit);
  placement.unsatisfied =
      placement.chosen ? unsatisfied_plans(placement, judge_needed()) : std::vector<std::string>{};
  if (!placement.unsatisfied.empty() && options.unsatisfied_is_infeasible && placement.feasible) {
    placement.feasible = false;
    placement.reason = "unsatisfiable";
    std::string note = "no pose found where every plan holds; the best one (kept as the pose) misses ";
    for (std::size_t i = 0; i < placement.unsatisfied.size(); ++i)
      note += (i == 0 ? "" : "; ") + placement.unsatisfied[i];
    placement.note = note;
  }
}

namespace {
// The whole support at 4 cm and 4 yaws: about 1500 poses on a 1.2 x 0.8 m table.
const SatisfyingSearchOptions kWholeSupportGrid{0.04, 4, 4000};
}  // namespace

int choice_rank(const Placement& placement, const PlanJudge& judge, const ValidationOptions& options) {
  if (!placement.chosen) return std::numeric_limits<int>::max();
  const ChosenPose& c = *placement.chosen;
  return preference_rank(c.pose, c.z, c.seen_support, &judge, options);
}

bool another_round_may_help(const Placement& placement, const CheckParams& check) {
  if (!placement.feasible && placement.reason == "no_free_space") return true;
  return check.exact_check && check.validation.prefer_satisfying && !placement.unsatisfied.empty();
}

void search_where_plans_hold(Placement& placement, PoseBatch& pool, const PlannerInputs& in, CostSet& costs,
                             const CheckParams& check) {
  if (!check.satisfying_search || !check.exact_check || !check.validation.prefer_satisfying) return;
  const std::shared_ptr<const ObjectModel> model = object_model_for(in.request);
  const PlanJudge judge(in.detections, in.plans, *model);
  if (!judge.active()) return;
  // A chosen pose at the edge of a plan is worth a search too: the check
  // prefers one with room to spare, and the grid may have it.
  const ValidationOptions& v = check.validation;
  // So is one where the camera did not see the table under it.
  const auto rank = [&](const Placement& p) { return choice_rank(p, judge, v); };
  const bool improvable = placement.chosen && rank(placement) > 0;
  if (!another_round_may_help(placement, check) && !improvable) return;
  const double yaw = placement.chosen                ? placement.chosen->pose.yaw
                     : !placement.candidates.empty() ? placement.candidates.front().pose.yaw
                                                     : 0.0;
  // The found poses are checked first, then the pool: the pool's best were
  // checked already (none free, or none where the plans hold), and ranked
  // together with them they could fill the check's budget (max_checked)
  // before a found pose is reached. Every found pose is checked.
  const auto validate_with = [&](const PoseBatch& found) {
    if (found.size() == 0) return;
    Placement searched;
    searched.candidates = rank_by_cost(found, costs);
    if (pool.size() > 0) {
      const std::vector<Candidate> rest = rank_by_cost(pool, costs);
      searched.candidates.insert(searched.candidates.end(), rest.begin(), rest.end());
    }
    append_poses(pool, found);  // later rounds rank the found poses with the rest
    ValidationOptions validation = check.validation;
    validation.max_checked = std::max(validation.max_checked, static_cast<int>(found.size()));
    finish_placement(searched, in, validation, check.keep, check.exact_check, &judge);
    if (placement.feasible && searched.feasible && rank(searched) > rank(placement)) return;
    placement = std::move(searched);
  };
  validate_with(satisfying_poses(judge, in, yaw, costs));
  // Nothing free near the plans either: the best free pose anywhere on the
  // support, returned with the plans it misses named (best_effort) or as
  // the best partial pose (infeasible), rather than no pose at all. The
  // lowest-cost poses are where the plans pull, in the clutter: a coarser
  // grid over the whole support, all of it checked, finds the free space.
  if (!placement.feasible && placement.reason == "no_free_space")
    validate_with(support_grid_poses(in, yaw, costs, kWholeSupportGrid));
}

void choose_unchecked(Placement& placement, const PlannerInputs& in, std::size_t index) {
  placement.chosen.reset();
  placement.feasible = false;
  if (in.detections.scene != nullptr)
    placement.T_camera_support = in.detections.scene->support.T_camera_support.matrix();
  if (index >= placement.candidates.size()) {
    placement.reason = "no_free_space";
    placement.note = "the planner produced no candidate";
    return;
  }
  const Pose2& pose = placement.candidates[index].pose;
  PoseBatch batch;
  batch.poses.resize(1, 3);
  batch.poses << pose.x, pose.y, pose.yaw;
  placement.chosen =
      make_chosen_pose(pose, resting_heights(batch, in.detections, in.plans)(0), static_cast<int>(index),
                       placement.T_camera_support, object_model_for(in.request)->T_model_file);
  placement.feasible = true;
  placement.reason.clear();
  placement.note.clear();
}

}  // namespace gopla::placement
