// The planners' search where every plan holds, on the single book: the
// judge's margin (a pose at the edge of a plan is taken only when no pose
// with room to spare is free), the region the plans allow, the grid search
// after the rounds, and the exact check's view of what the camera did not
// see (OccludedSpace) and of objects lying flat.
#include <cmath>

#include <gtest/gtest.h>

#include "gopla/kernel/error.hpp"
#include "gopla/placement/object_source.hpp"
#include "gopla/placement/occluded_space.hpp"
#include "gopla/placement/plan_judge.hpp"
#include "gopla/placement/planner_support.hpp"
#include "gopla/placement/pose_validation.hpp"
#include "gopla/placement/satisfying_search.hpp"
#include "gopla/stages/cost_set.hpp"
#include "gopla/types/resting_height.hpp"
#include "stage_fixture.hpp"

namespace gopla::test {
namespace {

Pose2 at(const TableScene& scene, double table_x, double table_y) {
  const Eigen::Vector2d p = scene.support_xy(table_x, table_y);
  return {p.x(), p.y(), 0.0};
}

Eigen::Vector2d xy(const Pose2& pose) {
  return {pose.x, pose.y};
}

// The farthest table x (1 mm steps) right of the book at which `holds` is true.
template <typename Holds>
double farthest_right(const TableScene& scene, Holds holds) {
  double last = 0;
  for (int mm = 120; mm < 600; ++mm) {
    const double x = 0.001 * mm;
    if (holds(at(scene, x, 0.05))) last = x;
  }
  return last;
}

TEST(PlanJudge, TheMarginKeepsPosesAwayFromTheEdgeOfAPlan) {
  const TableScene& scene = single_book();
  const Plans right = make_plans(scene, {{2, Relation::Right}});
  const auto model = placement::object_model_for(scene.request);
  const placement::PlanJudge judge(scene.detections, &right, *model);
  const double edge = farthest_right(scene, [&](const Pose2& p) { return judge.all_hold(p, 0.0); });
  const double inside =
      farthest_right(scene, [&](const Pose2& p) { return judge.all_hold_with_margin(p, 0.0, 0.02, 5.0); });
  EXPECT_GT(edge, 0.3);                     // book edge 0.075 + 0.20 gap + the mug's half width
  EXPECT_NEAR(edge - inside, 0.02, 0.003);  // the gap's margin, in x along the relation
  EXPECT_TRUE(judge.all_hold_with_margin(at(scene, 0.2, 0.05), 0.0, 0.0, 0.0));
  EXPECT_FALSE(judge.all_hold_with_margin(at(scene, -0.2, 0.05), 0.0, 0.0, 0.0));
  EXPECT_FALSE(judge.all_hold_with_margin({std::nan(""), 0.0, 0.0}, 0.0, 0.02, 5.0));

  // The exact check takes the pose with room to spare over a better-ranked one at the edge.
  Placement ranked;
  ranked.candidates = {{at(scene, edge - 0.005, 0.05), 1.0, {}}, {at(scene, 0.2, 0.05), 2.0, {}}};
  placement::choose_first_valid(ranked, *scene.detections.scene, *model, scene.detections, &right);
  ASSERT_TRUE(ranked.feasible) << ranked.reason << ": " << ranked.note;
  EXPECT_EQ(ranked.chosen->candidate, 1);
  // Without margins the better-ranked one at the edge is taken.
  placement::ValidationOptions no_margin;
  no_margin.gap_margin = 0;
  no_margin.angle_margin_deg = 0;
  Placement plain;
  plain.candidates = {{at(scene, edge - 0.005, 0.05), 1.0, {}}, {at(scene, 0.2, 0.05), 2.0, {}}};
  placement::choose_first_valid(plain, *scene.detections.scene, *model, scene.detections, &right, no_margin);
  ASSERT_TRUE(plain.feasible);
  EXPECT_EQ(plain.chosen->candidate, 0);
  // Only the edge one is there: it is taken, since every plan still holds.
  Placement edge_only;
  edge_only.candidates = {{at(scene, -0.2, 0.05), 1.0, {}}, {at(scene, edge - 0.005, 0.05), 2.0, {}}};
  placement::choose_first_valid(edge_only, *scene.detections.scene, *model, scene.detections, &right);
  ASSERT_TRUE(edge_only.feasible);
  EXPECT_EQ(edge_only.chosen->candidate, 1);
}

TEST(PlanJudge, TheRegionThePlansAllow) {
  const TableScene& scene = single_book();
  const auto model = placement::object_model_for(scene.request);
  const Plans right = make_plans(scene, {{2, Relation::Right}});
  const auto region = placement::PlanJudge(scene.detections, &right, *model).reachable_region();
  ASSERT_TRUE(region.has_value());
  const double edge = farthest_right(scene, [&](const Pose2& p) {
    return placement::PlanJudge(scene.detections, &right, *model).all_hold(p, 0.0);
  });
  EXPECT_TRUE(region->contains(xy(at(scene, edge, 0.05))));
  EXPECT_FALSE(region->contains(xy(at(scene, 0.6, 0.05))));
  const Plans on = make_plans(scene, {{2, Relation::On}});
  const auto top = placement::PlanJudge(scene.detections, &on, *model).reachable_region();
  ASSERT_TRUE(top.has_value());
  EXPECT_LT(top->sizes().maxCoeff(), 0.3);  // the book's top, about 0.15 x 0.25
  EXPECT_FALSE(placement::PlanJudge(scene.detections, nullptr, *model).reachable_region().has_value());
}

TEST(SatisfyingSearch, GridPosesWhereEveryPlanHolds) {
  const TableScene& scene = single_book();
  const Plans plans = make_plans(scene, {{2, Relation::Right}});
  const auto model = placement::object_model_for(scene.request);
  const placement::PlanJudge judge(scene.detections, &plans, *model);
  const PlannerInputs in{scene.request, scene.detections, &plans, nullptr};
  CostSet no_costs({});
  const PoseBatch found = placement::satisfying_poses(judge, in, 0.3, no_costs);
  ASSERT_GT(found.size(), 50);
  EXPECT_LE(found.size(), placement::SatisfyingSearchOptions{}.max_poses);
  const Eigen::VectorXd z = resting_heights(found, scene.detections, &plans);
  for (Eigen::Index i = 0; i < found.size(); ++i) {
    EXPECT_TRUE(judge.all_hold(found.at(i), z(i))) << i;
    EXPECT_GE(found.at(i).x, at(scene, 0.075, 0.0).x);
  }
  EXPECT_NEAR(std::remainder(found.at(0).yaw - 0.3, M_PI / 4), 0.0,
              1e-9);  // yaws from the hint, 45 deg apart
  placement::SatisfyingSearchOptions few;
  few.max_poses = 7;
  EXPECT_EQ(placement::satisfying_poses(judge, in, 0.0, no_costs, few).size(), 7);
  few.step = 0;
  EXPECT_THROW((void)placement::satisfying_poses(judge, in, 0.0, no_costs, few), InputError);
  const placement::PlanJudge idle(scene.detections, nullptr, *model);
  EXPECT_EQ(placement::satisfying_poses(idle, in, 0.0, no_costs).size(), 0);
}

TEST(SatisfyingSearch, TheWholeSupportWhenNothingNearThePlansIsFree) {
  const TableScene& scene = single_book();
  const Plans plans = make_plans(scene, {{2, Relation::Right}});
  const PlannerInputs in{scene.request, scene.detections, &plans, nullptr};
  CostSet no_costs({});
  placement::SatisfyingSearchOptions options;
  options.max_poses = 100000;
  const PoseBatch everywhere = placement::support_grid_poses(in, 0.0, no_costs, options);
  ASSERT_GT(everywhere.size(), 0);
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (Eigen::Index i = 0; i < everywhere.size(); ++i) {
    lo = lo.cwiseMin(Eigen::Vector2d(everywhere.at(i).x, everywhere.at(i).y));
    hi = hi.cwiseMax(Eigen::Vector2d(everywhere.at(i).x, everywhere.at(i).y));
  }
  // Both sides of the book, over (about) the whole table, which 2 cm steps fill.
  EXPECT_LT(lo.x(), at(scene, -0.5, 0.0).x);
  EXPECT_GT(hi.x(), at(scene, 0.5, 0.0).x);
  EXPECT_GE(lo.x(), scene.detections.support_min.x() - 1e-9);
  EXPECT_LE(hi.y(), scene.detections.support_max.y() + 1e-9);
  Detections unknown = scene.detections;
  unknown.support_min = unknown.support_max = Eigen::Vector2d::Zero();
  const PlannerInputs no_extent{scene.request, unknown, &plans, nullptr};
  EXPECT_EQ(placement::support_grid_poses(no_extent, 0.0, no_costs).size(), 0);
}

TEST(SatisfyingSearch, ThePoolCannotCrowdOutTheGrid) {
  // The rounds drew 1500 poses, all on the book: more than the check's
  // budget (max_checked 1000), and as good by the costs as the grid's.
  const TableScene& scene = single_book();
  const Plans plans = make_plans(scene, {{2, Relation::Right}});
  const PlannerInputs in{scene.request, scene.detections, &plans, nullptr};
  CostSet no_costs({});
  placement::CheckParams check;
  const Pose2 on_book = at(scene, 0.0, 0.05);
  PoseBatch pool;
  pool.poses.resize(1500, 3);
  for (Eigen::Index i = 0; i < pool.size(); ++i) pool.poses.row(i) << on_book.x, on_book.y, 0.001 * i;
  Placement placement;
  for (Eigen::Index i = 0; i < pool.size(); ++i) placement.candidates.push_back({pool.at(i), 1.0, {}});
  placement::finish_placement(placement, in, check.validation, check.keep);
  ASSERT_FALSE(placement.feasible);
  ASSERT_EQ(placement.reason, "no_free_space");
  placement::search_where_plans_hold(placement, pool, in, no_costs, check);
  ASSERT_TRUE(placement.feasible) << placement.reason << ": " << placement.note;
  EXPECT_TRUE(placement.unsatisfied.empty());
  EXPECT_GT(pool.size(), 1500);  // the grid's poses joined the pool for later rounds
}

TEST(SatisfyingSearch, AfterTheRoundsAPoseThatMissesAPlanIsReplaced) {
  const TableScene& scene = single_book();
  const Plans plans = make_plans(scene, {{2, Relation::Right}});
  const PlannerInputs in{scene.request, scene.detections, &plans, nullptr};
  CostSet no_costs({});
  placement::CheckParams check;
  // The rounds found only a free pose left of the book.
  PoseBatch pool;
  pool.poses.resize(1, 3);
  const Pose2 left = at(scene, -0.2, 0.05);
  pool.poses << left.x, left.y, left.yaw;
  Placement placement;
  placement.candidates = {{left, 1.0, {}}};
  placement::finish_placement(placement, in, check.validation, check.keep);
  ASSERT_TRUE(placement.feasible);
  ASSERT_EQ(placement.unsatisfied.size(), 1u);
  placement::search_where_plans_hold(placement, pool, in, no_costs, check);
  ASSERT_TRUE(placement.feasible) << placement.reason << ": " << placement.note;
  EXPECT_TRUE(placement.unsatisfied.empty());
  EXPECT_GT(placement.chosen->pose.x, at(scene, 0.075, 0.05).x);
  // A pose that holds its plan only at the edge is searched past too.
  const placement::PlanJudge judge(scene.detections, &plans, *placement::object_model_for(scene.request));
  const double edge = farthest_right(scene, [&](const Pose2& p) { return judge.all_hold(p, 0.0); });
  Placement at_edge;
  at_edge.candidates = {{at(scene, edge - 0.005, 0.05), 1.0, {}}};
  placement::finish_placement(at_edge, in, check.validation, check.keep);
  ASSERT_TRUE(at_edge.feasible);
  ASSERT_TRUE(at_edge.unsatisfied.empty());
  placement::search_where_plans_hold(at_edge, pool, in, no_costs, check);
  ASSERT_TRUE(at_edge.feasible);
  EXPECT_TRUE(judge.all_hold_with_margin(at_edge.chosen->pose, at_edge.chosen->z, check.validation.gap_margin,
                                         check.validation.angle_margin_deg));
  // Switched off, the pose stays.
  check.satisfying_search = false;
  Placement kept;
  kept.candidates = {{left, 1.0, {}}};
  placement::finish_placement(kept, in, check.validation, check.keep);
  placement::search_where_plans_hold(kept, pool, in, no_costs, check);
  EXPECT_EQ(kept.unsatisfied.size(), 1u);
}

TEST(OccludedSpace, TheBackOfWhatTheCameraSawIsSolid) {
  // A phone inside the book, under its cover: some 4 cm from every observed
  // point, free by the distances, but in the book's shadow.
  static const auto scene = render_table_scene("occluded-book",
                                               "support: { size: [1.2, 0.8] }\n"
                                               "objects:\n"
                                               "  - { id: 2, class: book, position: [0.0, 0.05], yaw: 0.0, "
                                               "size: [0.15, 0.25, 0.05], colour: blue }\n",
                                               "phone");
  const auto model = placement::object_model_for(scene->request);
  Placement ranked;
  ranked.candidates = {{at(*scene, 0.0, 0.05), 1.0, {}}, {at(*scene, 0.3, 0.05), 2.0, {}}};
  // The point distances alone (no columns under the book's observed top) take it.
  placement::ValidationOptions points_only;
  points_only.occupied_columns = false;
  points_only.seen_share = 0;  // the table under the book is unseen: that preference is another test's
  Placement distances = ranked;
  placement::choose_first_valid(distances, *scene->detections.scene, *model, scene->detections, nullptr,
                                points_only);
  ASSERT_TRUE(distances.feasible);
  EXPECT_EQ(distances.chosen->candidate, 0);
  placement::ValidationOptions occluded = points_only;
  occluded.occluded_depth = 0.08;
  Placement shadow = ranked;
  placement::choose_first_valid(shadow, *scene->detections.scene, *model, scene->detections, nullptr,
                                occluded);
  ASSERT_TRUE(shadow.feasible) << shadow.reason << ": " << shadow.note;
  EXPECT_EQ(shadow.chosen->candidate, 1);

  const Scene& seen = *scene->detections.scene;
  const placement::OccludedSpace space(seen.frame, seen.support, 0.08, 0.02);
  ASSERT_TRUE(space.active());
  Eigen::Matrix3Xd probe(3, 1);
  const Pose2 centre = at(*scene, 0.0, 0.05);
  probe << centre.x, centre.y, 0.025;  // mid-book
  EXPECT_TRUE(space.collides(probe, 0.02));
  probe(2, 0) = 0.12;  // above it, in view
  EXPECT_FALSE(space.collides(probe, 0.02));
  probe << std::nan(""), 0.0, 0.0;
  EXPECT_TRUE(space.collides(probe, 0.02));
  // No depth image, or no depth: nothing is occluded.
  Frame bare = seen.frame;
  bare.depth = DepthImage();
  EXPECT_FALSE(placement::OccludedSpace(bare, seen.support, 0.08, 0.02).active());
  EXPECT_FALSE(placement::OccludedSpace(seen.frame, seen.support, 0.0, 0.02).active());
  EXPECT_THROW(placement::OccludedSpace(seen.frame, seen.support, std::nan(""), 0.02), InputError);
}

TEST(PoseValidator, AnObjectLyingFlatIsAnObstacle) {
  // A fork lies flat, a few millimetres high: under the clearance that takes
  // low points for the table, yet its instance id says it is an object.
  static const auto scene =
      render_table_scene("flat-fork",
                         "support: { size: [1.2, 0.8] }\n"
                         "objects:\n"
                         "  - { id: 2, class: fork, position: [0.0, 0.05], yaw: 0.0 }\n",
                         "plate");
  const Detection& fork = scene->detection(2);
  ASSERT_LT(fork.size.z(), 0.015);
  const auto model = placement::object_model_for(scene->request);
  Placement ranked;
  ranked.candidates = {{{fork.center.x(), fork.center.y(), 0.0}, 1.0, {}}, {at(*scene, 0.35, 0.05), 2.0, {}}};
  // A clearance above the fork's height (a noisy table's): every fork point is low.
  placement::ValidationOptions options;
  options.support_clearance = 0.02;
  placement::choose_first_valid(ranked, *scene->detections.scene, *model, scene->detections, nullptr,
                                options);
  ASSERT_TRUE(ranked.feasible) << ranked.reason << ": " << ranked.note;
  EXPECT_EQ(ranked.chosen->candidate, 1);
}

}  // namespace
}  // namespace gopla::test
