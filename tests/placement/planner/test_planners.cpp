// The planners sampling and affordance_sampler alone, on rendered table tops
// with maps from relation_field: the ranked candidates, the chosen pose
// re-checked independently against the scene cloud, seeds, hypotheses and
// keep, refinement, and the infeasible answers.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "gopla/geometry/collision.hpp"
#include "gopla/geometry/mesh_io.hpp"
#include "gopla/geometry/mesh_sampling.hpp"
#include "gopla/geometry/procedural.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/placement/hypotheses.hpp"
#include "gopla/placement/object_source.hpp"
#include "gopla/types/scene.hpp"
#include "placement_checks.hpp"
#include "stage_fixture.hpp"

namespace gopla::test {
namespace {

// The offline pipeline's cost terms (pipelines/gopla-offline.yaml).
const std::string kOfflineCosts =
    "[{plugin: affordance, weight: 500}, {plugin: tsdf_collision, weight: 1000}, {plugin: support, weight: "
    "1000},"
    " {plugin: workspace, weight: 100}]";

Plans desk_plans() {
  return make_plans(crowded_desk(), {{3, Relation::Front}});
}

const AffordanceField& desk_field() {
  static const AffordanceField field = run_mapper(crowded_desk(), desk_plans());
  return field;
}

void expect_chosen_consistent(const Placement& p, const TableScene& scene) {
  ASSERT_TRUE(p.feasible) << p.reason << ": " << p.note;
  ASSERT_TRUE(p.chosen.has_value());
  EXPECT_TRUE(p.reason.empty());
  const ChosenPose& c = *p.chosen;
  ASSERT_GE(c.candidate, 0);
  ASSERT_LT(c.candidate, static_cast<int>(p.candidates.size()));
  const Pose2& q = p.candidates[static_cast<std::size_t>(c.candidate)].pose;
  EXPECT_DOUBLE_EQ(c.pose.x, q.x);
  EXPECT_DOUBLE_EQ(c.pose.y, q.y);
  EXPECT_DOUBLE_EQ(c.pose.yaw, q.yaw);
  // T_SO is the pose of the mesh file's frame; the model frame (footprint centre) is where `pose` says.
  const Eigen::Isometry3d T_model_file = placement::object_model_for(scene.request)->T_model_file;
  const Eigen::Matrix4d T_sm = c.T_support_object * T_model_file.inverse().matrix();
  EXPECT_NEAR(T_sm(0, 3), c.pose.x, 1e-12);
  EXPECT_NEAR(T_sm(1, 3), c.pose.y, 1e-12);
  EXPECT_NEAR(T_sm(2, 3), c.z, 1e-12);
  EXPECT_NEAR(std::atan2(T_sm(1, 0), T_sm(0, 0)), std::remainder(c.pose.yaw, 2 * M_PI), 1e-9);
  EXPECT_DOUBLE_EQ(c.resting_offset, T_model_file.translation().z());
  const Eigen::Matrix4d T_cs = scene.detections.scene->support.T_camera_support.matrix();
  EXPECT_LT((c.T_camera_object - T_cs * c.T_support_object).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((p.T_camera_support - T_cs).cwiseAbs().maxCoeff(), 1e-12);
  // Independently: no scene point but the table's within 9 mm of the object (the planner checks 1 cm
  // on other surface samples), and the footprint's corners on the table.
  EXPECT_FALSE(collides_with_scene(scene, c.T_camera_object, 0.009));
  EXPECT_TRUE(on_support(scene, c.T_support_object));
}

// Sorted by cost, best first; the chosen candidate may replace the last kept one.
void expect_sorted(const Placement& p) {
  std::size_t n = p.candidates.size();
  if (p.chosen && static_cast<std::size_t>(p.chosen->candidate) + 1 == n) --n;
  for (std::size_t i = 1; i < n; ++i) {
    ASSERT_LE(p.candidates[i - 1].cost, p.candidates[i].cost) << "candidate " << i;
  }
  if (p.chosen) {
    for (int i = 0; i < p.chosen->candidate; ++i)
      ASSERT_LE(p.candidates[static_cast<std::size_t>(i)].cost,
                p.candidates[static_cast<std::size_t>(p.chosen->candidate)].cost);
  }
}

TEST(SamplingPlanner, RankedValidatedAndInTheRelationsSector) {
  const TableScene& desk = crowded_desk();
  const Placement p = run_planner(desk, desk_plans(), desk_field(), "sampling", "{}", kOfflineCosts);
  EXPECT_EQ(p.candidates.size(), 10u);  // keep: 10
  expect_sorted(p);
  expect_chosen_consistent(p, desk);
  for (const Candidate& c : p.candidates) {
    ASSERT_EQ(c.breakdown.size(), 4u);
    double sum = 0;
    for (const auto& [id, value] : c.breakdown) sum += value;
    EXPECT_NEAR(c.cost, sum, 1e-9 * std::max(1.0, sum));
  }
  const Detection& keyboard = desk.detection(3);
  const double angle =
      std::atan2(p.chosen->pose.y - keyboard.center.y(), p.chosen->pose.x - keyboard.center.x());
  EXPECT_EQ(relation_for_angle(angle), Relation::Front) << angle * 180 / M_PI << " deg";
  ASSERT_EQ(p.cost_stats.size(), 4u);
  std::printf("chosen candidate %d, cost %.4g:", p.chosen->candidate,
              p.candidates[static_cast<std::size_t>(p.chosen->candidate)].cost);
  for (const auto& [id, value] : p.candidates[static_cast<std::size_t>(p.chosen->candidate)].breakdown)
    std::printf(" %s %.3g", id.c_str(), value);
  std::printf("\n");
}

TEST(SamplingPlanner, DeterministicForASeedDifferentForAnother) {
  const TableScene& desk = crowded_desk();
  const std::string params = "{hypotheses: 40, refine: 8, max_evaluations: 20, keep: 40, seed: ";
  const Placement a = run_planner(desk, desk_plans(), desk_field(), "sampling", params + "4}", kOfflineCosts);
  const Placement b = run_planner(desk, desk_plans(), desk_field(), "sampling", params + "4}", kOfflineCosts);
  const Placement c = run_planner(desk, desk_plans(), desk_field(), "sampling", params + "5}", kOfflineCosts);
  ASSERT_EQ(a.candidates.size(), b.candidates.size());
  for (std::size_t i = 0; i < a.candidates.size(); ++i) {
    EXPECT_EQ(a.candidates[i].pose.x, b.candidates[i].pose.x);
    EXPECT_EQ(a.candidates[i].pose.y, b.candidates[i].pose.y);
    EXPECT_EQ(a.candidates[i].pose.yaw, b.candidates[i].pose.yaw);
    EXPECT_EQ(a.candidates[i].cost, b.candidates[i].cost);
  }
  ASSERT_TRUE(a.chosen && b.chosen && c.chosen);
  EXPECT_EQ(a.chosen->candidate, b.chosen->candidate);
  int same = 0;
  for (const Candidate& x : c.candidates) {
    for (const Candidate& y : a.candidates) same += x.pose.x == y.pose.x && x.pose.y == y.pose.y ? 1 : 0;
  }
  EXPECT_EQ(same, 0) << "seed 5 drew the poses of seed 4";
  EXPECT_NE(a.chosen->pose.x, c.chosen->pose.x);
}

TEST(SamplingPlanner, HonoursHypothesesAndKeep) {
  const TableScene& desk = crowded_desk();
  const Placement all = run_planner(desk, desk_plans(), desk_field(), "sampling",
                                    "{hypotheses: 7, refine: 2, keep: 100, rounds: 1}", kOfflineCosts);
  EXPECT_EQ(all.candidates.size(), 7u);
  expect_sorted(all);
  const Placement three = run_planner(desk, desk_plans(), desk_field(), "sampling",
                                      "{hypotheses: 30, refine: 4, keep: 3}", kOfflineCosts);
  EXPECT_EQ(three.candidates.size(), 3u);
  ASSERT_TRUE(three.feasible) << three.note;
  EXPECT_LT(three.chosen->candidate, 3);
  expect_chosen_consistent(three, desk);
}

TEST(SamplingPlanner, RefinementNeverMakesTheBestCostWorse) {
  const TableScene& desk = crowded_desk();
  double gained = 0;
  for (const int seed : {0, 1, 2}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const std::string common = "hypotheses: 40, keep: 40, rounds: 1, seed: " + std::to_string(seed);
    const Placement raw = run_planner(desk, desk_plans(), desk_field(), "sampling",
                                      "{refine: 0, " + common + "}", kOfflineCosts);
    const Placement refined =
        run_planner(desk, desk_plans(), desk_field(), "sampling", "{" + common + "}", kOfflineCosts);
    ASSERT_FALSE(raw.candidates.empty());
    ASSERT_FALSE(refined.candidates.empty());
    const double best_raw = raw.candidates.front().cost, best_refined = refined.candidates.front().cost;
    EXPECT_LE(best_refined, best_raw + 1e-12);
    std::printf("seed %d: best total cost %.4g unrefined, %.4g refined\n", seed, best_raw, best_refined);
    gained = std::max(gained, best_raw - best_refined);
    // Pose for pose (the same draws; the 16 best moved): no candidate's cost got worse either.
    std::vector<double> a, b;
    for (const Candidate& c : raw.candidates) a.push_back(c.cost);
    for (const Candidate& c : refined.candidates) b.push_back(c.cost);
    double sum_a = 0, sum_b = 0;
    for (const double v : a) sum_a += v;
    for (const double v : b) sum_b += v;
    EXPECT_LE(sum_b, sum_a + 1e-9);
  }
  EXPECT_GT(gained, 1e-3) << "refinement improved nothing on any seed";
}

TEST(AffordanceSampler, RanksByTheCoarseMapWithoutCostTerms) {
  const TableScene& desk = crowded_desk();
  const AffordanceField& field = desk_field();
  // No jitter: every candidate sits on the field point it was drawn from.
  const Placement p = run_planner(desk, desk_plans(), field, "affordance_sampler",
                                  "{hypotheses: 60, jitter: 0.0, keep: 60}", "[]");
  ASSERT_EQ(p.candidates.size(), 60u);
  expect_chosen_consistent(p, desk);
  double previous = 2;
  for (const Candidate& c : p.candidates) {
    EXPECT_EQ(c.cost, 0.0);
    EXPECT_TRUE(c.breakdown.empty());
    Eigen::Index nearest = 0;
    const double d = (field.points.topRows<2>().colwise() - Eigen::Vector2d(c.pose.x, c.pose.y))
                         .colwise()
                         .norm()
                         .minCoeff(&nearest);
    ASSERT_LT(d, 1e-9);
    // Points of one (x, y) at several heights: the highest activation among them drew this pose.
    double activation = 0;
    for (Eigen::Index i = 0; i < field.size(); ++i) {
      if ((field.points.col(i).head<2>() - Eigen::Vector2d(c.pose.x, c.pose.y)).norm() < 1e-9)
        activation = std::max(activation, field.coarse(i));
    }
    EXPECT_LE(activation, previous + 1e-12);
    if (previous > 1) {
      EXPECT_GT(activation, 0.8) << "the best candidate is not near a coarse centre";
    }
    previous = activation;
  }
  // Cost terms, when given, are reported but do not change the order.
  const Placement with_costs = run_planner(desk, desk_plans(), field, "affordance_sampler",
                                           "{hypotheses: 60, jitter: 0.0, keep: 60}", kOfflineCosts);
  ASSERT_EQ(with_costs.candidates.size(), 60u);
  bool some_cost = false;
  for (std::size_t i = 0; i < 60; ++i) {
    EXPECT_EQ(with_costs.candidates[i].pose.x, p.candidates[i].pose.x);
    EXPECT_EQ(with_costs.candidates[i].breakdown.size(), 4u);
    some_cost = some_cost || with_costs.candidates[i].cost > 0;
  }
  EXPECT_TRUE(some_cost);
}

// "Larger": its narrower side exceeds the table's wider one (about 1.15 m of the desk is seen).
TEST(Planners, ObjectLargerThanTheTableIsTooLarge) {
  const TableScene& desk = crowded_desk();
  const Eigen::Vector2d room = desk.detections.support_max - desk.detections.support_min;
  ASSERT_LT(room.maxCoeff(), 1.2);
  Request request = desk.request;
  request.object = "slab";
  request.object_model = std::make_shared<const ObjectModel>(geometry::make_object_model(
      geometry::make_box_mesh({1.3f, 1.25f, 0.05f}), "slab", "test:slab", 512, 0));
  const AffordanceField field = run_mapper(request, desk.detections, desk_plans());
  for (const std::string plugin : {"sampling", "affordance_sampler"}) {
    SCOPED_TRACE(plugin);
    const Placement p =
        run_planner(request, desk.detections, desk_plans(), field, plugin, "{}", kOfflineCosts);
    EXPECT_FALSE(p.feasible);
    EXPECT_FALSE(p.chosen.has_value());
    EXPECT_EQ(p.reason, "object_too_large");
    EXPECT_NE(p.note.find("larger than"), std::string::npos) << p.note;
  }
}

// A 0.3 x 0.3 m table with two boxes on it, side by side, covering it: the spot right of
// the left box is the right box's.
TEST(Planners, OnlyFreeSpotTakenIsNoFreeSpace) {
  const auto scene =
      render_table_scene("no-room",
                         "support: { size: [0.3, 0.3] }\n"
                         "objects:\n"
                         "  - { id: 2, class: box, position: [-0.075, 0.0], size: [0.13, 0.28, 0.08] }\n"
                         "  - { id: 3, class: box, position: [0.075, 0.0], size: [0.13, 0.28, 0.08] }\n");
  ASSERT_NE(scene->detections.find(2), nullptr);
  ASSERT_NE(scene->detections.find(3), nullptr);
  const Plans plans = make_plans(*scene, {{2, Relation::Right}});
  const AffordanceField field = run_mapper(*scene, plans);
  for (const std::string plugin : {"sampling", "affordance_sampler"}) {
    SCOPED_TRACE(plugin);
    const Placement p = run_planner(*scene, plans, field, plugin, "{hypotheses: 40}", kOfflineCosts);
    EXPECT_FALSE(p.feasible);
    EXPECT_FALSE(p.chosen.has_value());
    EXPECT_EQ(p.reason, "no_free_space");
    EXPECT_NE(p.note.find("collide"), std::string::npos) << p.note;
    ASSERT_FALSE(p.candidates.empty());  // what was tried is still reported
    // Independently: every reported candidate touches a box or leaves the table.
    const Eigen::Matrix4d T_cs = scene->detections.scene->support.T_camera_support.matrix();
    for (const Candidate& c : p.candidates) {
      Eigen::Matrix4d T_so = Eigen::Matrix4d::Identity();
      T_so.topLeftCorner<2, 2>() << std::cos(c.pose.yaw), -std::sin(c.pose.yaw), std::sin(c.pose.yaw),
          std::cos(c.pose.yaw);
      T_so(0, 3) = c.pose.x;
      T_so(1, 3) = c.pose.y;
      EXPECT_TRUE(!on_support(*scene, T_so) || collides_with_scene(*scene, T_cs * T_so, 0.011))
          << c.pose.x << " " << c.pose.y << " " << c.pose.yaw;
    }
  }
}

// A map that is zero everywhere (plans no point satisfies) is the scene's
// answer, infeasible, not an error of the input (syn-hard/seed15/000038).
TEST(Planners, AnAffordanceMapZeroEverywhereIsNoFreeSpace) {
  AffordanceField field;
  field.points = Eigen::Matrix3Xd::Random(3, 50);
  field.composed = Eigen::VectorXd::Zero(50);
  try {
    (void)placement::draw_hypotheses(field, field.composed, placement::HypothesisOptions{});
    ADD_FAILURE() << "hypotheses drawn from a zero map";
  } catch (const InfeasibleError& e) {
    EXPECT_EQ(e.reason(), "no_free_space");
  }
}

}  // namespace
}  // namespace gopla::test
