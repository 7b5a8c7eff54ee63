// PlanJudge (the plans judged on the perceived footprints) and the exact
// check's preference for a free candidate where every plan holds
// (ValidationOptions::prefer_satisfying), on the single book: a pose right
// of it satisfies "right of the book", one left of it does not.
#include <cmath>

#include <gtest/gtest.h>

#include "gopla/placement/object_source.hpp"
#include "gopla/placement/plan_judge.hpp"
#include "gopla/placement/planner_support.hpp"
#include "gopla/placement/pose_validation.hpp"
#include "stage_fixture.hpp"

namespace gopla::test {
namespace {

Pose2 at(const TableScene& scene, double table_x, double table_y) {
  const Eigen::Vector2d p = scene.support_xy(table_x, table_y);
  return {p.x(), p.y(), 0.0};
}

Candidate candidate(const Pose2& pose, double cost) {
  return {pose, cost, {}};
}

TEST(PlanJudge, JudgesEachPlanOnThePerceivedFootprints) {
  const TableScene& scene = single_book();
  const Plans right = make_plans(scene, {{2, Relation::Right}});
  const auto model = placement::object_model_for(scene.request);
  const placement::PlanJudge judge(scene.detections, &right, *model);
  ASSERT_TRUE(judge.active());
  // The book spans x in [-0.075, 0.075]: 0.2 m to its right holds, 0.2 m to its left does not.
  EXPECT_TRUE(judge.all_hold(at(scene, 0.2, 0.05), 0.0));
  const auto left = judge.failed(at(scene, -0.2, 0.05), 0.0);
  ASSERT_EQ(left.size(), 1u);
  EXPECT_EQ(left[0].why, "direction");
  EXPECT_NEAR(left[0].angle_error_deg, 180.0, 5.0);
  // Right, but 0.45 m away: the gap fails.
  const auto far = judge.failed(at(scene, 0.55, 0.05), 0.0);
  ASSERT_EQ(far.size(), 1u);
  EXPECT_EQ(far[0].why, "gap");
  // A non-finite pose holds no plan (and is no crash).
  EXPECT_FALSE(judge.all_hold({std::nan(""), 0.0, 0.0}, 0.0));
  // Nothing to judge: no plans, or an anchor with no points in the scene.
  EXPECT_FALSE(placement::PlanJudge(scene.detections, nullptr, *model).active());
  Plans ghost = right;
  ghost.items[0].anchor_id = 42;
  EXPECT_FALSE(placement::PlanJudge(scene.detections, &ghost, *model).active());
}

TEST(PlanJudge, TheExactCheckPrefersAFreeCandidateWhereThePlansHold) {
  const TableScene& scene = single_book();
  const Plans right = make_plans(scene, {{2, Relation::Right}});
  const auto model = placement::object_model_for(scene.request);
  // Both free; the one ranked first is on the wrong side.
  Placement ranked;
  ranked.candidates = {candidate(at(scene, -0.2, 0.05), 1.0), candidate(at(scene, 0.2, 0.05), 2.0)};

  Placement preferred = ranked;
  placement::choose_first_valid(preferred, *scene.detections.scene, *model, scene.detections, &right);
  ASSERT_TRUE(preferred.feasible) << preferred.reason << ": " << preferred.note;
  EXPECT_EQ(preferred.chosen->candidate, 1);

  placement::ValidationOptions first_free;
  first_free.prefer_satisfying = false;
  Placement plain = ranked;
  placement::choose_first_valid(plain, *scene.detections.scene, *model, scene.detections, &right, first_free);
  ASSERT_TRUE(plain.feasible);
  EXPECT_EQ(plain.chosen->candidate, 0);

  // No free candidate satisfies the plans: the first free one, as without the preference.
  Placement wrong_only;
  wrong_only.candidates = {candidate(at(scene, -0.2, 0.05), 1.0), candidate(at(scene, 0.0, -0.2), 2.0)};
  placement::choose_first_valid(wrong_only, *scene.detections.scene, *model, scene.detections, &right);
  ASSERT_TRUE(wrong_only.feasible);
  EXPECT_EQ(wrong_only.chosen->candidate, 0);

  // A satisfying pose that collides (on the book's footprint, at table height) is never chosen.
  Placement colliding;
  colliding.candidates = {candidate(at(scene, -0.2, 0.05), 1.0), candidate(at(scene, 0.06, 0.05), 2.0)};
  placement::choose_first_valid(colliding, *scene.detections.scene, *model, scene.detections, &right);
  ASSERT_TRUE(colliding.feasible);
  EXPECT_EQ(colliding.chosen->candidate, 0);
}

TEST(PlanJudge, APlannerDrawsAgainWhileThePoseMissesAPlan) {
  placement::CheckParams check;
  Placement free_and_right;
  free_and_right.feasible = true;
  EXPECT_FALSE(placement::another_round_may_help(free_and_right, check));
  Placement misses = free_and_right;
  misses.unsatisfied = {"right box #2: 90.00 deg off its direction (at most 45)"};
  EXPECT_TRUE(placement::another_round_may_help(misses, check));
  Placement unsatisfiable = misses;
  unsatisfiable.feasible = false;
  unsatisfiable.reason = "unsatisfiable";
  EXPECT_TRUE(placement::another_round_may_help(unsatisfiable, check));
  Placement nothing_free;
  nothing_free.reason = "no_free_space";
  EXPECT_TRUE(placement::another_round_may_help(nothing_free, check));
  Placement too_large;
  too_large.reason = "object_too_large";
  EXPECT_FALSE(placement::another_round_may_help(too_large, check));
  // Without the preference (or the exact check) a missed plan is no reason to draw again.
  check.validation.prefer_satisfying = false;
  EXPECT_FALSE(placement::another_round_may_help(misses, check));
  EXPECT_TRUE(placement::another_round_may_help(nothing_free, check));
  check.validation.prefer_satisfying = true;
  check.exact_check = false;
  EXPECT_FALSE(placement::another_round_may_help(misses, check));
}

}  // namespace
}  // namespace gopla::test
