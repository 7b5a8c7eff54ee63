// The two no-network baselines of the benchmark (box_sampler, random_free),
// the planners' `exact_check: false` (the paper's ablations V3/V4, measured
// without an exact check), and the pipeline files that configure them.
// Cheap: one book on a table, or a 0.3 m table covered by two boxes; the
// baselines read no affordance map, so none is computed for them.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gopla/geometry/collision.hpp"
#include "gopla/geometry/mesh_sampling.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/kernel/pipeline.hpp"
#include "gopla/placement/object_source.hpp"
#include "gopla/placement/placement_geometry.hpp"
#include "gopla/placement/pose_validation.hpp"
#include "gopla/types/resting_height.hpp"
#include "gopla/types/scene.hpp"
#include "placement_checks.hpp"
#include "stage_fixture.hpp"

namespace gopla::test {
namespace {

// A 0.3 x 0.3 m table covered by two boxes side by side: no room for a mug.
const TableScene& covered_table() {
  static const std::shared_ptr<const TableScene> scene =
      render_table_scene("covered",
                         "support: { size: [0.3, 0.3] }\n"
                         "objects:\n"
                         "  - { id: 2, class: box, position: [-0.075, 0.0], size: [0.13, 0.28, 0.08] }\n"
                         "  - { id: 3, class: box, position: [0.075, 0.0], size: [0.13, 0.28, 0.08] }\n");
  return *scene;
}

// The baselines ignore the map: an empty one stands in for the mapper's.
const AffordanceField kNoMap;

// What the planners' own exact check says of each pose ("" when it passes), at its resting height.
std::vector<std::string> verdicts(const TableScene& scene, const Plans* plans,
                                  const std::vector<Pose2>& poses) {
  const placement::PoseValidator validator(
      *scene.detections.scene, *placement::object_model_for(scene.request), scene.detections, plans);
  PoseBatch batch;
  batch.poses.resize(static_cast<Eigen::Index>(poses.size()), 3);
  for (std::size_t i = 0; i < poses.size(); ++i)
    batch.poses.row(static_cast<Eigen::Index>(i)) << poses[i].x, poses[i].y, poses[i].yaw;
  const Eigen::VectorXd z = resting_heights(batch, scene.detections, plans);
  return validator.check(poses, std::vector<double>(z.data(), z.data() + z.size()));
}
std::string verdict(const TableScene& scene, const Plans* plans, const Pose2& pose) {
  return verdicts(scene, plans, {pose}).front();
}

// The chosen pose is candidate `index`, its transforms consistent with it.
void expect_chosen_is(const Placement& p, const TableScene& scene, int index) {
  ASSERT_TRUE(p.feasible) << p.reason << ": " << p.note;
  ASSERT_TRUE(p.chosen.has_value());
  EXPECT_TRUE(p.reason.empty());
  ASSERT_EQ(p.chosen->candidate, index);
  const Pose2& q = p.candidates.at(static_cast<std::size_t>(index)).pose;
  EXPECT_EQ(p.chosen->pose.x, q.x);
  EXPECT_EQ(p.chosen->pose.y, q.y);
  EXPECT_EQ(p.chosen->pose.yaw, q.yaw);
  const Eigen::Matrix4d T_so =
      (placement::support_T_object(q, p.chosen->z) * placement::object_model_for(scene.request)->T_model_file)
          .matrix();
  EXPECT_LT((p.chosen->T_support_object - T_so).cwiseAbs().maxCoeff(), 1e-12);
  const Eigen::Matrix4d T_cs = scene.detections.scene->support.T_camera_support.matrix();
  EXPECT_LT((p.T_camera_support - T_cs).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((p.chosen->T_camera_object - T_cs * T_so).cwiseAbs().maxCoeff(), 1e-12);
}

// Half of the anchor's footprint (oriented box) projected on the unit direction d.
double half_extent(const Detection& a, const Eigen::Vector2d& d) {
  const Eigen::Vector2d u(std::cos(a.yaw), std::sin(a.yaw)), v(-u.y(), u.x());
  return 0.5 * (a.size.x() * std::abs(d.dot(u)) + a.size.y() * std::abs(d.dot(v)));
}

void expect_in_box(const Placement& p, const Eigen::Vector2d& centre, double side) {
  for (const Candidate& c : p.candidates) {
    EXPECT_LE(std::abs(c.pose.x - centre.x()), side / 2 + 1e-12) << c.pose.x << " " << c.pose.y;
    EXPECT_LE(std::abs(c.pose.y - centre.y()), side / 2 + 1e-12) << c.pose.x << " " << c.pose.y;
    EXPECT_GE(c.pose.yaw, -std::numbers::pi);
    EXPECT_LT(c.pose.yaw, std::numbers::pi);
    EXPECT_EQ(c.cost, 0.0);
    EXPECT_TRUE(c.breakdown.empty());
  }
}

TEST(BoxSampler, FivePointsInTheBoxWhereThePlanPoints) {
  const TableScene& scene = single_book();
  const Detection& book = scene.detection(2);
  for (const Relation r : {Relation::Left, Relation::Behind, Relation::RightFront}) {
    SCOPED_TRACE(std::string(to_string(r)));
    const Plans plans = make_plans(scene, {{2, r}});
    const Placement p = run_planner(scene, plans, kNoMap, "box_sampler");
    ASSERT_EQ(p.candidates.size(), 5u);  // points: 5
    const double angle = *relation_angle(r);
    const Eigen::Vector2d d(std::cos(angle), std::sin(angle));
    const Eigen::Vector2d centre = book.center.head<2>() + (half_extent(book, d) + 0.10) * d;
    expect_in_box(p, centre, 0.20);
    for (const Candidate& c : p.candidates) {
      // Along the relation at least as far as the box allows: its point is the footprint's
      // extent plus 0.10 m beyond the centre, and the box reaches back 0.10 (|dx| + |dy|) from it
      // (beyond the whole footprint for left, behind, ...; for a diagonal a corner reaches back more).
      const double along = (Eigen::Vector2d(c.pose.x, c.pose.y) - book.center.head<2>()).dot(d);
      EXPECT_GE(along, half_extent(book, d) + 0.10 - 0.10 * d.cwiseAbs().sum() - 1e-9);
      if (r == Relation::Left) {  // left of every point of the book's footprint
        EXPECT_LT(c.pose.x, book.center.x() - half_extent(book, Eigen::Vector2d::UnitX()) + 1e-9);
      }
    }
    expect_chosen_is(p, scene, 0);
    EXPECT_EQ(p.chosen->z, 0.0);  // on the plane
  }
  // Two plans: the box around the mean of their points (left and right of the book: its centre).
  const Placement both = run_planner(scene, make_plans(scene, {{2, Relation::Left}, {2, Relation::Right}}),
                                     kNoMap, "box_sampler", "{points: 20, box_size: 0.1}");
  ASSERT_EQ(both.candidates.size(), 20u);
  expect_in_box(both, book.center.head<2>(), 0.1);
}

TEST(BoxSampler, OnTheAnchorAndWithoutPlans) {
  const TableScene& scene = single_book();
  const Detection& book = scene.detection(2);
  const Plans on = make_plans(scene, {{2, Relation::On}});
  const Placement p = run_planner(scene, on, kNoMap, "box_sampler", "{points: 30}");
  ASSERT_EQ(p.candidates.size(), 30u);
  expect_in_box(p, book.center.head<2>(), 0.2);
  expect_chosen_is(p, scene, 0);
  const bool over_book = footprint_contains(book, p.chosen->pose.x, p.chosen->pose.y);
  EXPECT_NEAR(p.chosen->z, over_book ? book.center.z() + book.size.z() / 2 : 0.0, 1e-12);
  // No plans (or only unknown anchors): the box is centred on the support's extent.
  const Eigen::Vector2d middle = 0.5 * (scene.detections.support_min + scene.detections.support_max);
  const Placement none = run_planner(scene, Plans{}, kNoMap, "box_sampler", "{points: 10, box_size: 0.5}");
  ASSERT_EQ(none.candidates.size(), 10u);
  expect_in_box(none, middle, 0.5);
  const Placement unknown = run_planner(scene, make_plans(scene, {{99, Relation::Left}}), kNoMap,
                                        "box_sampler", "{points: 10, box_size: 0.5}");
  expect_in_box(unknown, middle, 0.5);
}

TEST(BoxSampler, DeterministicFromTheSeed) {
  const TableScene& scene = single_book();
  const Plans plans = make_plans(scene, {{2, Relation::Front}});
  const Placement a = run_planner(scene, plans, kNoMap, "box_sampler", "{seed: 3}");
  const Placement b = run_planner(scene, plans, kNoMap, "box_sampler", "{seed: 3}");
  const Placement c = run_planner(scene, plans, kNoMap, "box_sampler", "{seed: 4}");
  const Placement zero = run_planner(scene, plans, kNoMap, "box_sampler");
  const Placement zero_again = run_planner(scene, plans, kNoMap, "box_sampler", "{seed: 0}");
  ASSERT_EQ(a.candidates.size(), 5u);
  ASSERT_EQ(b.candidates.size(), 5u);
  ASSERT_EQ(c.candidates.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(a.candidates[i].pose.x, b.candidates[i].pose.x);
    EXPECT_EQ(a.candidates[i].pose.y, b.candidates[i].pose.y);
    EXPECT_EQ(a.candidates[i].pose.yaw, b.candidates[i].pose.yaw);
    EXPECT_NE(a.candidates[i].pose.x, c.candidates[i].pose.x);
    EXPECT_EQ(zero.candidates[i].pose.x, zero_again.candidates[i].pose.x);
  }
}

// Right of the left box is the right box: every point of the box collides or
// leaves the table, and the first is returned all the same.
TEST(BoxSampler, ChosenIsTheFirstEvenWhenItCollides) {
  const TableScene& scene = covered_table();
  const Plans plans = make_plans(scene, {{2, Relation::Right}});
  const Placement p = run_planner(scene, plans, kNoMap, "box_sampler");
  ASSERT_EQ(p.candidates.size(), 5u);
  expect_chosen_is(p, scene, 0);
  EXPECT_FALSE(verdict(scene, &plans, p.chosen->pose).empty());
  EXPECT_TRUE(collides_with_scene(scene, p.chosen->T_camera_object, 0.011) ||
              !on_support(scene, p.chosen->T_support_object));
}

TEST(RandomFree, ChosenPassesTheExactCheck) {
  const TableScene& scene = single_book();
  const Plans plans = make_plans(scene, {{2, Relation::Left}});
  const Placement p = run_planner(scene, plans, kNoMap, "random_free", "{keep: 200}");
  ASSERT_EQ(p.candidates.size(), 200u);  // hypotheses: 200, in draw order
  const Eigen::Vector2d lo = scene.detections.support_min, hi = scene.detections.support_max;
  for (const Candidate& c : p.candidates) {
    EXPECT_GE(c.pose.x, lo.x());
    EXPECT_LE(c.pose.x, hi.x());
    EXPECT_GE(c.pose.y, lo.y());
    EXPECT_LE(c.pose.y, hi.y());
  }
  ASSERT_TRUE(p.feasible) << p.note;
  const int chosen = p.chosen->candidate;
  expect_chosen_is(p, scene, chosen);
  // The first that passes: every draw before it fails the check.
  std::vector<Pose2> tried;
  for (int i = 0; i <= chosen; ++i) tried.push_back(p.candidates[static_cast<std::size_t>(i)].pose);
  const std::vector<std::string> v = verdicts(scene, nullptr, tried);
  for (int i = 0; i < chosen; ++i) EXPECT_FALSE(v[static_cast<std::size_t>(i)].empty()) << i;
  EXPECT_TRUE(v.back().empty()) << v.back();
  EXPECT_EQ(p.chosen->z, 0.0);
  EXPECT_FALSE(collides_with_scene(scene, p.chosen->T_camera_object, 0.009));
  EXPECT_TRUE(on_support(scene, p.chosen->T_support_object));
  // keep trims the report and keeps the chosen one in it.
  const Placement kept = run_planner(scene, plans, kNoMap, "random_free", "{keep: 1}");
  ASSERT_EQ(kept.candidates.size(), 1u);
  ASSERT_TRUE(kept.chosen.has_value());
  EXPECT_EQ(kept.chosen->candidate, 0);
  EXPECT_EQ(kept.chosen->pose.x, p.chosen->pose.x);
}

TEST(RandomFree, IgnoresThePlans) {
  const TableScene& scene = single_book();
  const Placement left = run_planner(scene, make_plans(scene, {{2, Relation::Left}}), kNoMap, "random_free");
  const Placement on = run_planner(scene, make_plans(scene, {{2, Relation::On}}), kNoMap, "random_free");
  const Placement none = run_planner(scene, Plans{}, kNoMap, "random_free");
  const Placement seed = run_planner(scene, Plans{}, kNoMap, "random_free", "{seed: 1}");
  ASSERT_TRUE(left.chosen && on.chosen && none.chosen && seed.chosen);
  for (const Placement* p : {&on, &none}) {
    ASSERT_EQ(p->candidates.size(), left.candidates.size());
    for (std::size_t i = 0; i < left.candidates.size(); ++i) {
      EXPECT_EQ(p->candidates[i].pose.x, left.candidates[i].pose.x);
      EXPECT_EQ(p->candidates[i].pose.y, left.candidates[i].pose.y);
    }
    EXPECT_EQ(p->chosen->candidate, left.chosen->candidate);
    EXPECT_EQ(p->chosen->pose.x, left.chosen->pose.x);
    EXPECT_EQ(p->chosen->z, 0.0);  // not on the book, though a plan says so
  }
  EXPECT_NE(seed.chosen->pose.x, none.chosen->pose.x);
}

TEST(RandomFree, CoveredSupportIsNoFreeSpace) {
  const TableScene& scene = covered_table();
  const Placement p = run_planner(scene, make_plans(scene, {{2, Relation::Right}}), kNoMap, "random_free");
  EXPECT_FALSE(p.feasible);
  EXPECT_FALSE(p.chosen.has_value());
  EXPECT_EQ(p.reason, "no_free_space");
  EXPECT_NE(p.note.find("none of the 200"), std::string::npos) << p.note;
  EXPECT_EQ(p.candidates.size(), 10u);  // keep: 10, what was tried is reported
}

// exact_check: false returns the best-ranked candidate, unchecked: on the
// covered table it collides (with the check, both answer no_free_space).
TEST(ExactCheck, OffReturnsTheTopCandidateEvenWhenItCollides) {
  const TableScene& scene = covered_table();
  const Plans plans = make_plans(scene, {{2, Relation::Right}});
  const AffordanceField field = run_mapper(scene, plans);
  const std::string costs = "[{plugin: support, weight: 1000}, {plugin: workspace, weight: 100}]";
  for (const std::string plugin : {"affordance_sampler", "sampling"}) {
    SCOPED_TRACE(plugin);
    const std::string params = "{hypotheses: 20, refine: 0, exact_check: false}";
    const Placement p =
        run_planner(scene, plans, field, plugin,
                    plugin == "sampling" ? params : "{hypotheses: 20, exact_check: false}", costs);
    ASSERT_EQ(p.candidates.size(), 10u);
    expect_chosen_is(p, scene, 0);
    EXPECT_FALSE(verdict(scene, &plans, p.chosen->pose).empty());
    EXPECT_TRUE(collides_with_scene(scene, p.chosen->T_camera_object, 0.011) ||
                !on_support(scene, p.chosen->T_support_object));
    if (plugin == "sampling") {
      for (std::size_t i = 1; i < p.candidates.size(); ++i)
        EXPECT_LE(p.candidates[i - 1].cost, p.candidates[i].cost);
    }
  }
}

// The benchmark's pipeline files: they validate, and configure what they say.
TEST(BaselinePipelines, ValidateAndConfigureThePlanner) {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(GOPLA_SOURCE_DIR) / "pipelines";
  struct Expected {
    const char* file;
    const char* plugin;
    std::optional<bool> exact_check;
    std::size_t costs;
  };
  for (const Expected& e : {Expected{"baselines/box_sampler.yaml", "box_sampler", std::nullopt, 0},
                            Expected{"baselines/random_free.yaml", "random_free", std::nullopt, 0},
                            Expected{"ablations/v3_no_planner.yaml", "affordance_sampler", false, 4},
                            Expected{"ablations/v4_no_guidance.yaml", "sampling", false, 2}}) {
    SCOPED_TRACE(e.file);
    ASSERT_TRUE(fs::exists(root / e.file));
    const Diagnostics d = Pipeline::validate_file(placement_registry(), root / e.file);
    EXPECT_FALSE(d.has_errors()) << d.str();
    const Pipeline pipeline = Pipeline::load_file(placement_registry(), root / e.file);
    bool found = false;
    for (const StageSummary& s : pipeline.stages()) {
      if (s.id != "plan") continue;
      found = true;
      EXPECT_EQ(s.plugin, e.plugin);
      EXPECT_EQ(s.costs.size(), e.costs);
      if (e.exact_check) {
        EXPECT_EQ(s.params.get<bool>("exact_check"), *e.exact_check);
      }
    }
    EXPECT_TRUE(found);
  }
}

}  // namespace
}  // namespace gopla::test
