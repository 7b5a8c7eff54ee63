// The single-stage runner (run_single_stage) and partial results of a failed run.
#include <gtest/gtest.h>

#include "gopla/kernel/error.hpp"
#include "gopla/kernel/pipeline.hpp"
#include "gopla/kernel/stage_runner.hpp"
#include "gopla/types/affordance.hpp"
#include "gopla/types/detections.hpp"
#include "gopla/types/placement.hpp"
#include "gopla/types/plans.hpp"
#include "gopla/types/request.hpp"
#include "gopla_test/fixture_plugins.hpp"
#include "support/support.hpp"

namespace gopla_test {
namespace {

gopla::Detections two_boxes() {
  gopla::Detections d;
  for (int id : {4, 7}) {
    gopla::Detection det;
    det.id = id;
    det.class_name = "box";
    det.center = Eigen::Vector3d(0.1 * id, 0, 0);
    d.items.push_back(det);
  }
  return d;
}

class StageRunner : public testing::Test {
 protected:
  gopla::Registry registry_ = fixture_registry();
  gopla::RunInputs inputs_{{"request", gopla::Payload::make(gopla::Request{})},
                           {"detections", gopla::Payload::make(two_boxes())}};
};

TEST_F(StageRunner, RunsOneStageOnHandMadeInputs) {
  const auto result = gopla::run_single_stage(
      registry_, "kind: translator\nplugin: rules\nparams: { relation: behind }", inputs_);
  ASSERT_EQ(result.timings.size(), 1u);
  EXPECT_EQ(result.timings[0].id, "stage");
  const auto& plans = result.find("stage.plans")->get<gopla::Plans>();
  ASSERT_EQ(plans.items.size(), 2u);
  EXPECT_EQ(plans.items[1].anchor_id, 7);
  EXPECT_EQ(plans.items[1].relation, gopla::Relation::Behind);
}

TEST_F(StageRunner, APlannerGetsItsCostTerms) {
  gopla::AffordanceField field;
  field.points = Eigen::Matrix3Xd::Zero(3, 3);
  field.points.row(0) << -0.2, 0.0, 0.3;
  field.composed = Eigen::VectorXd::Ones(3);
  inputs_["affordance"] = gopla::Payload::make(field);
  inputs_["plans"] = gopla::Payload::make(gopla::Plans{});
  const auto result = gopla::run_single_stage(registry_, R"(
id: planner
kind: planner
plugin: grid
params: { hypotheses: 5 }
costs:
  - { plugin: distance, weight: 2 }
)",
                                              inputs_);
  const auto& placement = result.find("planner.placement")->get<gopla::Placement>();
  ASSERT_FALSE(placement.candidates.empty());
  ASSERT_EQ(placement.cost_stats.size(), 1u);
  EXPECT_EQ(placement.cost_stats[0].plugin, "distance");
  EXPECT_GT(placement.cost_stats[0].evaluations, 0);
}

TEST_F(StageRunner, BadInputIsReported) {
  EXPECT_THROW((void)gopla::run_single_stage(registry_, "kind: [translator", inputs_), gopla::InputError);
  EXPECT_THROW((void)gopla::run_single_stage(registry_, "- not a map", inputs_), gopla::InputError);
  // A translator without detections to read: the graph does not validate.
  const gopla::RunInputs only_request{{"request", gopla::Payload::make(gopla::Request{})}};
  EXPECT_THROW((void)gopla::run_single_stage(registry_, "kind: translator\nplugin: rules", only_request),
               gopla::ValidationError);
}

TEST(PartialResults, AFailedRunHandsOverWhatTheEarlierStagesMade) {
  gopla::Registry registry = fixture_registry();
  gopla::Pipeline p = gopla::Pipeline::load_string(registry, R"(gopla: 1
name: partial
stages:
  - { id: detect, kind: detector, plugin: boxes, params: { count: 2 } }
  - { id: translate, kind: translator, plugin: rules }
  - { id: map, kind: mapper, plugin: field }
  - id: plan
    kind: planner
    plugin: grid
    costs:
      - { plugin: distance, params: { fail: true } }
)");
  gopla::RunResult partial;
  gopla::RunOptions options;
  options.partial = &partial;
  EXPECT_THROW((void)p.run({{"request", gopla::Payload::make(gopla::Request{})}}, options), gopla::Error);
  EXPECT_EQ(partial.timings.size(), 3u);  // detect, translate, map
  ASSERT_NE(partial.find("detect.detections"), nullptr);
  EXPECT_EQ(partial.find("detect.detections")->get<gopla::Detections>().items.size(), 2u);
  EXPECT_EQ(partial.find("plan.placement"), nullptr);
}

TEST(InfeasibleErrors, KeepTheirReasonThroughTheExecutor) {
  const gopla::InfeasibleError e("anchor_not_found", "no teapot");
  EXPECT_EQ(e.reason(), "anchor_not_found");
  EXPECT_STREQ(e.what(), "no teapot");
}

}  // namespace
}  // namespace gopla_test
