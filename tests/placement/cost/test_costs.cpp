// The cost terms affordance, tsdf_collision, support and workspace, made by
// their factories and prepared on the rendered crowded desk: gradients against
// central differences, zero where nothing is wrong, positive where something
// is, the reductions, and the weights a planner applies.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "gopla/placement/affordance_maps.hpp"
#include "gopla/placement/object_source.hpp"
#include "stage_fixture.hpp"

namespace gopla::test {
namespace {

using Gradient = Eigen::Array<double, Eigen::Dynamic, 3>;

// Poses uniform in a box (x, y) with any yaw.
PoseBatch random_poses(int count, Eigen::Vector2d lo, Eigen::Vector2d hi, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y()),
      yaw(-std::numbers::pi, std::numbers::pi);
  PoseBatch batch;
  batch.poses.resize(count, 3);
  for (int i = 0; i < count; ++i) batch.poses.row(i) << ux(rng), uy(rng), yaw(rng);
  return batch;
}

struct GradientReport {
  int compared = 0;      // (pose, component) pairs compared
  int skipped = 0;       // pairs where the difference quotient itself is unstable (a kink within the step)
  int nonzero = 0;       // compared pairs with a gradient above the floor
  double max_error = 0;  // relative to max(|finite difference|, floor)
  double mean_error = 0;
  int over = 0;  // compared pairs above the tolerance
};

// Central differences with step h per component (one batch). A pair whose
// forward and backward differences disagree by more than 2 `tolerance`
// straddles a kink of the piecewise-smooth cost within the step (where the
// central difference is off by at most half that disagreement) and is
// skipped; the others must match the analytic gradient within `tolerance`.
// Steps are chosen so that the curvature alone (h f'') stays under that.
GradientReport check_gradient(PreparedCost& cost, const PoseBatch& poses, const Eigen::Vector3d& h,
                              double floor, double tolerance) {
  const Eigen::Index n = poses.size();
  PoseBatch probe;
  probe.poses.resize(6 * n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) {
      for (int s = 0; s < 2; ++s) {
        probe.poses.row(6 * i + 2 * c + s) = poses.poses.row(i);
        probe.poses(6 * i + 2 * c + s, c) += s == 0 ? h(c) : -h(c);
      }
    }
  }
  const Eigen::ArrayXd f = cost.evaluate(probe);
  Gradient g;
  const Eigen::ArrayXd f0 = cost.evaluate(poses, &g);
  GradientReport r;
  double sum = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) {
      const Eigen::Index k = 6 * i + 2 * c;
      const double fd = (f(k) - f(k + 1)) / (2 * h(c));
      const double forward = (f(k) - f0(i)) / h(c), backward = (f0(i) - f(k + 1)) / h(c);
      const double scale = std::max(std::abs(fd), floor);
      if (std::abs(forward - backward) > 2 * tolerance * scale) {
        ++r.skipped;
        continue;
      }
      const double error = std::abs(g(i, c) - fd) / scale;
      ++r.compared;
      if (std::abs(fd) > floor) ++r.nonzero;
      if (error > tolerance) ++r.over;
      r.max_error = std::max(r.max_error, error);
      sum += error;
    }
  }
  r.mean_error = r.compared > 0 ? sum / r.compared : 0;
  std::printf(
      "gradient: %d compared (%d non-zero), %d skipped at kinks, %d over %.0e; relative error max %.3g, mean "
      "%.3g\n",
      r.compared, r.nonzero, r.skipped, r.over, tolerance, r.max_error, r.mean_error);
  return r;
}

const AffordanceField& desk_field() {
  static const AffordanceField field =
      run_mapper(crowded_desk(), make_plans(crowded_desk(), {{3, Relation::Front}}));
  return field;
}

Plans desk_plans() {
  return make_plans(crowded_desk(), {{3, Relation::Front}});
}

Eigen::Vector3d mug_size(const TableScene& scene) {
  return placement::object_model_for(scene.request)->size().cast<double>();
}

// ---- affordance -------------------------------------------------------------------------------

TEST(AffordanceCost, GradientMatchesCentralDifferences) {
  PreparedCost cost("affordance", crowded_desk(), desk_plans(), &desk_field());
  const PoseBatch poses = random_poses(150, {-0.55, -0.38}, {0.55, 0.38}, 1);
  // Squared distances to the nearest high point: smooth between nearest-neighbour switches.
  const GradientReport r = check_gradient(cost, poses, Eigen::Vector3d(1e-7, 1e-7, 1e-7), 1e-3, 1e-5);
  EXPECT_GE(r.compared, 400);
  EXPECT_GE(r.nonzero, 300);
  EXPECT_EQ(r.over, 0) << "max relative error " << r.max_error;
}

TEST(AffordanceCost, LowAtTheTargetHighFarFromIt) {
  const TableScene& desk = crowded_desk();
  PreparedCost cost("affordance", desk, desk_plans(), &desk_field());
  const Eigen::Vector3d target =
      placement::relation_target(desk.detection(3), Relation::Front, mug_size(desk));
  const double at_target = cost.at(target.x(), target.y(), 0.0);
  const double beside = cost.at(target.x() + 0.3, target.y(), 0.0);
  EXPECT_GT(at_target, 0.0);  // object points above the table are never on a scene point
  EXPECT_LT(at_target, 0.01);
  EXPECT_GT(beside, 0.05);  // ~ (0.3 m)^2 minus the high region's half width
  EXPECT_LT(beside, 0.12);
  // mean: the cost does not grow with the object's point count; sum: it does, exactly.
  for (const int points : {32, 200}) {
    PreparedCost mean("affordance", desk, desk_plans(), &desk_field(), {{"object_points", points}});
    PreparedCost sum("affordance", desk, desk_plans(), &desk_field(),
                     {{"object_points", points}, {"reduction", "sum"}});
    const PoseBatch poses = random_poses(20, {-0.5, -0.3}, {0.5, 0.3}, 2);
    Gradient gm, gs;
    const Eigen::ArrayXd m = mean.evaluate(poses, &gm), s = sum.evaluate(poses, &gs);
    EXPECT_LT(((s - points * m).abs() / s.abs().max(1e-12)).maxCoeff(), 1e-9);
    EXPECT_LT((gs - points * gm).abs().maxCoeff(), 1e-9 * std::max(1.0, gs.abs().maxCoeff()));
  }
}

// ---- tsdf_collision ---------------------------------------------------------------------------

TEST(TsdfCollisionCost, GradientMatchesCentralDifferences) {
  const TableScene& desk = crowded_desk();
  PreparedCost cost("tsdf_collision", desk, desk_plans(), nullptr);
  // Poses overlapping the detected objects' edges, where the field has a slope.
  PoseBatch poses;
  poses.poses.resize(0, 3);
  std::uint32_t seed = 10;
  for (const Detection& d : desk.detections.items) {
    const Eigen::Vector2d half = d.size.head<2>().cwiseAbs() / 2 + Eigen::Vector2d::Constant(0.05);
    const PoseBatch near = random_poses(16, d.center.head<2>() - half, d.center.head<2>() + half, seed++);
    PoseBatch merged;
    merged.poses.resize(poses.size() + near.size(), 3);
    merged.poses << poses.poses, near.poses;
    poses = std::move(merged);
  }
  // Trilinear interpolation: the gradient jumps across cell faces (1 cm). Steps of 20 µm make a
  // crossing rare; the ones that happen show as unstable quotients and are skipped. The field is float.
  const GradientReport r = check_gradient(cost, poses, Eigen::Vector3d(2e-5, 2e-5, 2e-4), 1e-3, 2e-2);
  EXPECT_GE(r.nonzero, 150);
  EXPECT_LE(r.skipped, r.compared / 3);
  EXPECT_LE(r.over, r.compared / 100) << "max relative error " << r.max_error;
  EXPECT_LT(r.mean_error, 2e-3);
}

TEST(TsdfCollisionCost, ZeroInFreeSpacePositiveInsideObjects) {
  const TableScene& desk = crowded_desk();
  PreparedCost cost("tsdf_collision", desk, desk_plans(), nullptr);
  // Free table between the phone and the pen, in front of the keyboard.
  Gradient g;
  const Eigen::Vector2d spot = desk.support_xy(-0.02, -0.30);
  for (const double yaw : {0.0, 0.7, 2.0}) {
    const Eigen::ArrayXd free = cost.evaluate(one_pose(spot.x(), spot.y(), yaw), &g);
    EXPECT_DOUBLE_EQ(free(0), 0.0) << "yaw " << yaw;
    EXPECT_DOUBLE_EQ(g.abs().maxCoeff(), 0.0);
  }
  // Where the red mug (5), the bowl (10), the can (13) and the bottle (9) stand.
  for (const int id : {5, 10, 13, 9}) {
    const Detection& d = desk.detection(id);
    EXPECT_GT(cost.at(d.center.x(), d.center.y(), 0.0), 1e-3) << d.class_name;
  }
  // Half over the bowl: the gradient pushes away from it (descent increases the distance).
  const Detection& bowl = desk.detection(10);
  const double x = bowl.center.x() - bowl.size.x() / 2, y = bowl.center.y();
  const Eigen::ArrayXd c = cost.evaluate(one_pose(x, y, 0.0), &g);
  ASSERT_GT(c(0), 0.0);
  EXPECT_GT(g(0, 0), 0.0) << "the bowl lies in +x";
  EXPECT_LT(cost.at(x - 0.02, y, 0.0), c(0));
}

TEST(TsdfCollisionCost, SumIsObjectPointsTimesMean) {
  const TableScene& desk = crowded_desk();
  const int points = 256;
  PreparedCost mean("tsdf_collision", desk, desk_plans(), nullptr, {{"object_points", points}});
  PreparedCost sum("tsdf_collision", desk, desk_plans(), nullptr,
                   {{"object_points", points}, {"reduction", "sum"}});
  const Detection& bowl = desk.detection(10);
  const PoseBatch poses =
      random_poses(40, bowl.center.head<2>().array() - 0.12, bowl.center.head<2>().array() + 0.12, 4);
  Gradient gm, gs;
  const Eigen::ArrayXd m = mean.evaluate(poses, &gm), s = sum.evaluate(poses, &gs);
  EXPECT_GT((m > 0).count(), 10);
  EXPECT_LT((s - points * m).abs().maxCoeff(), 1e-9 * std::max(1.0, s.maxCoeff()));
  EXPECT_LT((gs - points * gm).abs().maxCoeff(), 1e-9 * std::max(1.0, gs.abs().maxCoeff()));
}

// ---- support ----------------------------------------------------------------------------------

TEST(SupportCost, GradientMatchesCentralDifferences) {
  PreparedCost cost("support", crowded_desk(), desk_plans(), nullptr);
  // Around the table's edges: partly off.
  const PoseBatch poses = random_poses(200, {-0.7, -0.48}, {0.7, 0.48}, 5);
  const GradientReport r = check_gradient(cost, poses, Eigen::Vector3d(1e-7, 1e-7, 1e-7), 1e-4, 1e-5);
  EXPECT_GE(r.nonzero, 100);
  EXPECT_EQ(r.over, 0) << "max relative error " << r.max_error;
}

TEST(SupportCost, ZeroOnTheTablePositiveOffIt) {
  const TableScene& desk = crowded_desk();
  const Detections& d = desk.detections;
  PreparedCost cost("support", desk, desk_plans(), nullptr);
  Gradient g;
  const Eigen::Vector2d mid = (d.support_min + d.support_max) / 2;
  const Eigen::ArrayXd on = cost.evaluate(one_pose(mid.x(), mid.y(), 0.4), &g);
  EXPECT_DOUBLE_EQ(on(0), 0.0);
  EXPECT_DOUBLE_EQ(g.abs().maxCoeff(), 0.0);
  // Wholly past the right edge by 0.2 m (yaw 0, within the table's depth): every footprint sample is 0.2 m
  // out.
  const double out = cost.evaluate(one_pose(d.support_max.x() + 0.2, mid.y(), 0.0), &g)(0);
  EXPECT_NEAR(out, 0.2, 1e-9);
  EXPECT_NEAR(g(0, 0), 1.0, 1e-9);
  EXPECT_NEAR(g(0, 1), 0.0, 1e-9);
  // Half over the front edge: some overhang, pulled back (+y).
  const double half = cost.evaluate(one_pose(mid.x(), d.support_min.y(), 0.0), &g)(0);
  EXPECT_GT(half, 0.0);
  EXPECT_LT(half, 0.05);
  EXPECT_LT(g(0, 1), 0.0);
  // `inset` shrinks the region: near the edge it now costs.
  PreparedCost inset("support", desk, desk_plans(), nullptr, {{"inset", 0.1}});
  const Eigen::Vector3d mug = mug_size(desk);
  const double x = d.support_max.x() - mug.x() / 2 - 0.02;
  EXPECT_DOUBLE_EQ(cost.at(x, mid.y(), 0.0), 0.0);
  EXPECT_GT(inset.at(x, mid.y(), 0.0), 0.0);
}

TEST(SupportCost, OnPlanKeepsTheObjectOnTheAnchorsTop) {
  // Book 6 (0.15 x 0.25 m footprint, yaw 0.3) of the desk; the mug fits on it.
  const TableScene& desk = crowded_desk();
  const Detection& book = desk.detection(6);
  PreparedCost cost("support", desk, make_plans(desk, {{6, Relation::On}}), nullptr);
  EXPECT_DOUBLE_EQ(cost.at(book.center.x(), book.center.y(), book.yaw), 0.0);
  EXPECT_GT(cost.at(book.center.x() + 0.2, book.center.y(), book.yaw), 0.05);  // on the table beside it
  const GradientReport r = check_gradient(
      cost, random_poses(100, book.center.head<2>().array() - 0.2, book.center.head<2>().array() + 0.2, 6),
      Eigen::Vector3d(1e-7, 1e-7, 1e-7), 1e-4, 1e-5);
  EXPECT_GE(r.nonzero, 100);
  EXPECT_EQ(r.over, 0);
}

// ---- workspace --------------------------------------------------------------------------------

TEST(WorkspaceCost, GradientMatchesCentralDifferences) {
  PreparedCost cost("workspace", crowded_desk(), desk_plans(), nullptr);
  // Wide of the table: corners leave the image at the sides and at the far edge.
  const PoseBatch poses = random_poses(200, {-1.3, -0.4}, {1.3, 1.6}, 7);
  // The term's own gradient is a central difference with a 1e-4 step: compared with one of 4e-4.
  const GradientReport r = check_gradient(cost, poses, Eigen::Vector3d(4e-4, 4e-4, 4e-4), 1e-3, 1e-3);
  EXPECT_GE(r.nonzero, 150);
  EXPECT_EQ(r.over, 0) << "max relative error " << r.max_error;
}

TEST(WorkspaceCost, ZeroInViewPositiveOutOfTheImage) {
  const TableScene& desk = crowded_desk();
  PreparedCost cost("workspace", desk, desk_plans(), nullptr);
  Gradient g;
  const Eigen::Vector2d centre = desk.support_xy(0.0, 0.0), front = desk.support_xy(0.3, -0.3);
  EXPECT_DOUBLE_EQ(cost.evaluate(one_pose(centre.x(), centre.y(), 0.3), &g)(0), 0.0);
  EXPECT_DOUBLE_EQ(g.abs().maxCoeff(), 0.0);
  EXPECT_DOUBLE_EQ(cost.at(front.x(), front.y(), 0.0), 0.0);
  const double right = cost.evaluate(one_pose(centre.x() + 1.5, centre.y(), 0.0), &g)(0);
  EXPECT_GT(right, 0.1);
  EXPECT_GT(g(0, 0), 0.0) << "further right, further out";
  EXPECT_GT(cost.at(centre.x() - 1.5, centre.y(), 0.0), 0.1);
  // Under and behind the camera.
  const Eigen::Vector3d eye = desk.camera_in_support();
  EXPECT_GT(cost.at(eye.x(), eye.y() - 0.3, 0.0), 0.1);
  // Monotone outwards.
  EXPECT_GT(cost.at(centre.x() + 2.0, centre.y(), 0.0), right);
  // Out of reach: max_distance 0.5 m, the camera is about a metre away.
  PreparedCost reach("workspace", desk, desk_plans(), nullptr, {{"max_distance", 0.5}});
  EXPECT_GT((eye - Eigen::Vector3d(centre.x(), centre.y(), 0.0)).norm(), 0.9);
  EXPECT_GT(reach.at(centre.x(), centre.y(), 0.0), 8 * 0.3);
}

// ---- weights, as a planner applies them -------------------------------------------------------

TEST(CostWeights, PlannerBreakdownIsWeightTimesTheTerm) {
  const TableScene& desk = crowded_desk();
  const Placement placement = run_planner(
      desk, desk_plans(), desk_field(), "sampling", "{hypotheses: 40, refine: 0, keep: 40, seed: 2}",
      "[{plugin: affordance, weight: 500}, {plugin: support, weight: 1000}, {plugin: workspace, weight: 100},"
      " {id: heavy_support, plugin: support, weight: 3}, {plugin: tsdf_collision, weight: 1000, enabled: "
      "false}]");
  ASSERT_GE(placement.candidates.size(), 20u);
  PreparedCost affordance("affordance", desk, desk_plans(), &desk_field());
  PreparedCost support("support", desk, desk_plans(), nullptr);
  PreparedCost workspace("workspace", desk, desk_plans(), nullptr);
  for (const Candidate& c : placement.candidates) {
    ASSERT_EQ(c.breakdown.size(), 4u);  // the disabled term is not reported
    double sum = 0;
    for (const auto& [id, value] : c.breakdown) sum += value;
    EXPECT_NEAR(c.cost, sum, 1e-9 * std::max(1.0, sum));
    const double a = affordance.at(c.pose.x, c.pose.y, c.pose.yaw);
    const double s = support.at(c.pose.x, c.pose.y, c.pose.yaw);
    const double w = workspace.at(c.pose.x, c.pose.y, c.pose.yaw);
    EXPECT_EQ(c.breakdown[0].first, "affordance");
    EXPECT_NEAR(c.breakdown[0].second, 500 * a, 1e-9 * std::max(1.0, 500 * a));
    EXPECT_EQ(c.breakdown[1].first, "support");
    EXPECT_NEAR(c.breakdown[1].second, 1000 * s, 1e-9 * std::max(1.0, 1000 * s));
    EXPECT_EQ(c.breakdown[2].first, "workspace");
    EXPECT_NEAR(c.breakdown[2].second, 100 * w, 1e-9 * std::max(1.0, 100 * w));
    EXPECT_EQ(c.breakdown[3].first, "heavy_support");
    EXPECT_NEAR(c.breakdown[3].second, 3 * s, 1e-9 * std::max(1.0, 3 * s));
  }
}

}  // namespace
}  // namespace gopla::test
