// The planner `diffusion` alone, with a small randomly initialised model (the
// test's own checkpoint) and relation_field's analytic map of `right` of a
// book in a corner of a large free table: whatever the untrained net proposes
// (it collapses its hypotheses near the scene's centre, free here), the exact
// check must accept the chosen pose (checked again independently); the same
// seed gives the same poses; the guidance lowers the cost of the final
// hypotheses; the errors of a missing or wrong checkpoint and of a missing map.
#include <cmath>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "gopla/kernel/error.hpp"
#include "gopla/kernel/pipeline.hpp"
#include "learned_fixture.hpp"
#include "placement_checks.hpp"

namespace gopla::test {
namespace {

// One book (id 2) in the back-left corner of an empty 1.2 x 0.8 m table, placing a mug.
const TableScene& corner_book() {
  static const std::shared_ptr<const TableScene> scene =
      render_table_scene("corner-book",
                         "support: { size: [1.2, 0.8] }\n"
                         "objects:\n"
                         "  - { id: 2, class: book, position: [-0.4, 0.2], yaw: 0.0, size: [0.15, 0.25, "
                         "0.05], colour: blue }\n");
  return *scene;
}

Plans book_plans() {
  return make_plans(corner_book(), {{2, Relation::Right}});
}

const AffordanceField& book_field() {
  static const AffordanceField field = run_mapper(corner_book(), book_plans());
  return field;
}

double mean_cost(const Placement& p) {
  double sum = 0;
  for (const Candidate& c : p.candidates) sum += c.cost;
  return p.candidates.empty() ? 0.0 : sum / static_cast<double>(p.candidates.size());
}

TEST(DiffusionPlanner, ChosenPoseIsFreeOnALargeTable) {
  const TableScene& scene = corner_book();
  const Placement p = run_diffusion(scene, book_plans(), book_field(), "seed: 1", kLearnedCosts);
  ASSERT_FALSE(p.candidates.empty());
  EXPECT_LE(p.candidates.size(), 10u);  // keep: 10
  for (std::size_t i = 1; i + 1 < p.candidates.size(); ++i)
    EXPECT_LE(p.candidates[i - 1].cost, p.candidates[i].cost) << "candidate " << i;
  for (const Candidate& c : p.candidates) {
    double sum = 0;
    for (const auto& [id, value] : c.breakdown) sum += value;
    EXPECT_NEAR(sum, c.cost, 1e-9 * (1 + std::abs(c.cost)));
    EXPECT_EQ(c.breakdown.size(), 4u);
  }
  ASSERT_EQ(p.cost_stats.size(), 4u);
  // Most of the table is free: the exact check finds a free candidate (were
  // nothing free, the answer would have to be no_free_space, never a colliding pose).
  ASSERT_TRUE(p.feasible) << p.reason << ": " << p.note;
  EXPECT_TRUE(p.reason.empty());
  ASSERT_TRUE(p.chosen.has_value());
  const ChosenPose& c = *p.chosen;
  ASSERT_LT(c.candidate, static_cast<int>(p.candidates.size()));
  EXPECT_DOUBLE_EQ(c.pose.x, p.candidates[static_cast<std::size_t>(c.candidate)].pose.x);
  EXPECT_DOUBLE_EQ(c.pose.y, p.candidates[static_cast<std::size_t>(c.candidate)].pose.y);
  EXPECT_NEAR(c.z, 0.0, 1e-12);  // on the table
  // Independently of the planner's validator: fresh surface samples 9 mm from the scene, on the table.
  EXPECT_FALSE(collides_with_scene(scene, c.T_camera_object, 0.009));
  EXPECT_TRUE(on_support(scene, c.T_support_object));
}

TEST(DiffusionPlanner, SameSeedSamePosesAnotherSeedOthers) {
  const TableScene& scene = corner_book();
  const std::string params = "hypotheses: 16, keep: 16, exact_check: false";
  const Placement a = run_diffusion(scene, book_plans(), book_field(), params + ", seed: 4", kLearnedCosts);
  const Placement b = run_diffusion(scene, book_plans(), book_field(), params + ", seed: 4", kLearnedCosts);
  const Placement c = run_diffusion(scene, book_plans(), book_field(), params + ", seed: 5", kLearnedCosts);
  ASSERT_EQ(a.candidates.size(), 16u);
  ASSERT_EQ(b.candidates.size(), 16u);
  for (std::size_t i = 0; i < a.candidates.size(); ++i) {
    EXPECT_EQ(a.candidates[i].pose.x, b.candidates[i].pose.x) << i;
    EXPECT_EQ(a.candidates[i].pose.y, b.candidates[i].pose.y) << i;
    EXPECT_EQ(a.candidates[i].pose.yaw, b.candidates[i].pose.yaw) << i;
  }
  ASSERT_TRUE(a.chosen && b.chosen && c.chosen);
  EXPECT_EQ(a.chosen->pose.x, b.chosen->pose.x);
  EXPECT_EQ(a.chosen->pose.y, b.chosen->pose.y);
  bool differs = false;
  for (std::size_t i = 0; i < a.candidates.size() && i < c.candidates.size(); ++i)
    differs = differs || a.candidates[i].pose.x != c.candidates[i].pose.x;
  EXPECT_TRUE(differs);
}

TEST(DiffusionPlanner, GuidanceLowersTheCostOfTheFinalHypotheses) {
  const TableScene& scene = corner_book();
  // Every hypothesis reported, unchecked: the candidates are all the final poses with their guided cost.
  // No refinement afterwards: it would lower both costs and call the terms itself.
  const std::string params = "hypotheses: 40, keep: 40, exact_check: false, seed: 2, refine: 0";
  const Placement guided =
      run_diffusion(scene, book_plans(), book_field(), params + ", guidance: true", kLearnedCosts);
  const Placement unguided =
      run_diffusion(scene, book_plans(), book_field(), params + ", guidance: false", kLearnedCosts);
  ASSERT_EQ(guided.candidates.size(), 40u);
  ASSERT_EQ(unguided.candidates.size(), 40u);
  EXPECT_LT(mean_cost(guided), mean_cost(unguided));
  EXPECT_LE(guided.candidates.front().cost, unguided.candidates.front().cost);
  // Guidance calls the cost terms at every step; without it, only the final ranking does.
  ASSERT_FALSE(guided.cost_stats.empty());
  ASSERT_FALSE(unguided.cost_stats.empty());
  EXPECT_EQ(unguided.cost_stats.front().evaluations, 1);
  EXPECT_GT(guided.cost_stats.front().evaluations, 1);
}

TEST(DiffusionPlanner, NoCostTermsNoGuidanceStillPlaces) {
  const TableScene& scene = corner_book();
  const Placement p =
      run_diffusion(scene, book_plans(), book_field(), "hypotheses: 8, keep: 8, exact_check: false", "[]");
  EXPECT_EQ(p.candidates.size(), 8u);
  EXPECT_TRUE(p.feasible);
  for (const Candidate& c : p.candidates) EXPECT_EQ(c.cost, 0.0);
}

TEST(DiffusionPlanner, NoAffordanceMapIsAnInputError) {
  const TableScene& scene = corner_book();
  EXPECT_THROW((void)run_diffusion(scene, book_plans(), AffordanceField{}, "", kLearnedCosts), InputError);
}

TEST(DiffusionPlanner, TooManyStepsForTheCheckpointIsAnInputError) {
  // The test's checkpoint was made with 20 diffusion steps.
  try {
    (void)run_diffusion(corner_book(), book_plans(), book_field(), "steps: 50", "[]");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("steps"), std::string::npos) << e.what();
  }
}

std::string planner_load_error(const std::string& checkpoint) {
  const std::string yaml =
      "gopla: 1\nstages:\n"
      "  - { id: detect, kind: detector, plugin: gt_instances }\n"
      "  - { id: translate, kind: translator, plugin: rule_based }\n"
      "  - { id: map, kind: mapper, plugin: relation_field }\n"
      "  - { id: plan, kind: planner, plugin: diffusion, params: { checkpoint: '" +
      checkpoint + "' } }\n";
  // Validation constructs the stage, so it refuses the checkpoint too, at the stage's line.
  EXPECT_TRUE(Pipeline::validate_string(placement_registry(), yaml).has_errors());
  try {
    (void)Pipeline::load_string(placement_registry(), yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "the pipeline loaded with checkpoint " << checkpoint;
  return {};
}

TEST(DiffusionPlanner, MissingOrMapperCheckpointFailsAtLoadNamingTheFile) {
  const std::string missing = planner_load_error((learned_checkpoints().dir / "no-such-planner.pt").string());
  EXPECT_NE(missing.find("no-such-planner.pt"), std::string::npos) << missing;
  EXPECT_NE(missing.find("stage 'plan'"), std::string::npos) << missing;
  const std::string mapper = planner_load_error(learned_checkpoints().mapper.string());
  EXPECT_NE(mapper.find(learned_checkpoints().mapper.string()), std::string::npos) << mapper;
}

}  // namespace
}  // namespace gopla::test
