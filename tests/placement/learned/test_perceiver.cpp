// The mapper `perceiver` alone, with a small randomly initialised model (the
// test's own checkpoint): per-plan maps of the field's size in [0, 1], the
// fine and coarse composition, `max_plans`, determinism, and the errors of a
// missing checkpoint, a planner checkpoint and an anchor that is not there.
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "gopla/kernel/error.hpp"
#include "gopla/kernel/pipeline.hpp"
#include "gopla/kernel/stage_runner.hpp"
#include "gopla/placement/affordance_maps.hpp"
#include "learned_fixture.hpp"

namespace gopla::test {
namespace {

void expect_unit_map(const Eigen::VectorXd& m, Eigen::Index size, const char* what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(m.size(), size);
  EXPECT_TRUE(m.allFinite());
  EXPECT_GE(m.minCoeff(), 0.0);
  EXPECT_LE(m.maxCoeff(), 1.0);
}

TEST(PerceiverMapper, PerPlanFineAndCoarseMapsOnTheCrowdedDesk) {
  const TableScene& scene = crowded_desk();  // data/demo/crowded-desk.yaml
  const Plans plans = make_plans(scene, {{3, Relation::Front}, {3, Relation::Left}});
  const AffordanceField field = run_perceiver(scene, plans);
  EXPECT_EQ(field.size(), 2048);
  EXPECT_TRUE(field.points.allFinite());
  ASSERT_EQ(field.per_plan.size(), 2u);
  expect_unit_map(field.per_plan[0], field.size(), "plan 0");
  expect_unit_map(field.per_plan[1], field.size(), "plan 1");
  expect_unit_map(field.composed, field.size(), "fine");
  expect_unit_map(field.coarse, field.size(), "coarse");
  EXPECT_GE(field.centers.cols(), 1);
  EXPECT_LE(field.centers.cols(), 2);  // top_k: 2
  EXPECT_GT(field.coarse.maxCoeff(), 0.0);
  EXPECT_LT((field.composed - placement::compose_fine(field.per_plan)).cwiseAbs().maxCoeff(), 1e-12);
  // The two plans differ in their relation only: the network sees it.
  EXPECT_GT((field.per_plan[0] - field.per_plan[1]).cwiseAbs().maxCoeff(), 0.0);
}

TEST(PerceiverMapper, MaxPlansOneMapsTheFirstPlanOnly) {
  const TableScene& scene = single_book();
  const Plans plans = make_plans(scene, {{2, Relation::Left}, {2, Relation::Behind}});
  const AffordanceField one = run_perceiver(scene, plans, "max_plans: 1");
  ASSERT_EQ(one.per_plan.size(), 1u);
  // A single map is its own fine composition.
  EXPECT_EQ(one.composed, one.per_plan[0]);
  const AffordanceField first = run_perceiver(scene, make_plans(scene, {{2, Relation::Left}}));
  ASSERT_EQ(first.per_plan.size(), 1u);
  EXPECT_EQ(first.per_plan[0], one.per_plan[0]);
  // max_plans beyond the plans maps them all.
  EXPECT_EQ(run_perceiver(scene, plans, "max_plans: 5").per_plan.size(), 2u);
}

TEST(PerceiverMapper, SameSeedSameField) {
  const TableScene& scene = single_book();
  const Plans plans = make_plans(scene, {{2, Relation::Right}});
  const AffordanceField a = run_perceiver(scene, plans, "seed: 3");
  const AffordanceField b = run_perceiver(scene, plans, "seed: 3");
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.composed, b.composed);
  EXPECT_EQ(a.coarse, b.coarse);
}

TEST(PerceiverMapper, UnknownAnchorIsInfeasible) {
  const TableScene& scene = single_book();
  Plans plans = make_plans(scene, {{2, Relation::Left}});
  plans.items.push_back({77, "lamp", Relation::Front});
  try {
    (void)run_perceiver(scene, plans);
    FAIL() << "no error";
  } catch (const InfeasibleError& e) {
    EXPECT_EQ(e.reason(), "anchor_not_found");
    EXPECT_NE(std::string(e.what()).find("77"), std::string::npos) << e.what();
  }
}

TEST(PerceiverMapper, NoPlanIsAnInputError) {
  const TableScene& scene = single_book();
  EXPECT_THROW((void)run_perceiver(scene, Plans{}), InputError);
}

// V1: a checkpoint conditioned on the instruction needs no plans; the words
// reach the map.
TEST(PerceiverMapper, AnInstructionCheckpointMapsTheRawInstructionWithoutPlans) {
  const TableScene& scene = crowded_desk();
  const AffordanceField field = run_instruction_perceiver(scene, "Put the mug to the left of the book.");
  EXPECT_EQ(field.size(), 2048);
  ASSERT_EQ(field.per_plan.size(), 1u);
  expect_unit_map(field.per_plan[0], field.size(), "the instruction's map");
  EXPECT_EQ(field.composed, field.per_plan[0]);
  expect_unit_map(field.coarse, field.size(), "coarse");
  const AffordanceField other = run_instruction_perceiver(scene, "Put the mug behind the lamp.");
  EXPECT_GT((other.per_plan[0] - field.per_plan[0]).cwiseAbs().maxCoeff(), 0.0);
  try {
    (void)run_instruction_perceiver(scene, "");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no instruction"), std::string::npos) << e.what();
  }
}

// The checkpoint is loaded with the pipeline: a bad one fails at validation and at load, naming the file.
std::string load_error(const std::string& checkpoint) {
  const std::string yaml =
      "gopla: 1\nstages:\n"
      "  - { id: detect, kind: detector, plugin: gt_instances }\n"
      "  - { id: translate, kind: translator, plugin: rule_based }\n"
      "  - { id: map, kind: mapper, plugin: perceiver, params: { checkpoint: '" +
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

TEST(PerceiverMapper, MissingCheckpointFailsAtLoadNamingTheFile) {
  const fs::path missing = learned_checkpoints().dir / "no-such-mapper.pt";
  const std::string message = load_error(missing.string());
  EXPECT_NE(message.find("no-such-mapper.pt"), std::string::npos) << message;
  EXPECT_NE(message.find("stage 'map'"), std::string::npos) << message;
  // Relative: every place looked in is named.
  const std::string relative = load_error("models/no-such-mapper.pt");
  EXPECT_NE(relative.find("models/no-such-mapper.pt"), std::string::npos) << relative;
}

TEST(PerceiverMapper, PlannerCheckpointIsRejectedNamingTheFile) {
  const std::string message = load_error(learned_checkpoints().planner.string());
  EXPECT_NE(message.find(learned_checkpoints().planner.string()), std::string::npos) << message;
}

TEST(PerceiverMapper, CorruptedCheckpointIsRejectedNamingTheFile) {
  const fs::path bad = learned_checkpoints().dir / "garbage-mapper.pt";
  {
    std::ofstream out(bad);
    out << "not a checkpoint\n";
  }
  const std::string message = load_error(bad.string());
  EXPECT_NE(message.find("garbage-mapper.pt"), std::string::npos) << message;
}

}  // namespace
}  // namespace gopla::test
