// Command-line overrides (`--set STAGE.PARAM=VALUE`): what they change and
// where their errors point (--set:INDEX:COLUMN).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gopla/kernel/pipeline.hpp"
#include "gopla/types/placement.hpp"
#include "gopla/types/request.hpp"
#include "gopla_test/fixture_plugins.hpp"
#include "support/pipelines.hpp"
#include "support/support.hpp"

namespace gopla_test {
namespace {

using gopla::LoadOptions;
using gopla::Override;
using gopla::Pipeline;

class Overrides : public testing::Test {
 protected:
  static LoadOptions with(std::vector<std::string> texts) {
    LoadOptions options;
    int index = 1;
    for (auto& t : texts) options.overrides.push_back(Override{std::move(t), index++});
    return options;
  }

  std::vector<gopla::StageSummary> load(std::vector<std::string> texts) {
    return Pipeline::load_string(registry_, kBasePipeline, "p.yaml", with(std::move(texts))).stages();
  }

  gopla::Diagnostics validate(std::vector<std::string> texts, const char* yaml_text = kBasePipeline) {
    return Pipeline::validate_string(registry_, yaml_text, "p.yaml", with(std::move(texts)));
  }

  gopla::Registry registry_ = fixture_registry();
};

TEST_F(Overrides, SetsParameters) {
  const auto stages = load({"detect.count=7", "plan.step=0.5"});
  EXPECT_EQ(stages[0].params.get<int>("count"), 7);
  EXPECT_DOUBLE_EQ(stages[3].params.get<double>("step"), 0.5);
  EXPECT_EQ(stages[3].params.get<int>("hypotheses"), 5);  // untouched
}

TEST_F(Overrides, LaterOverrideWins) {
  EXPECT_EQ(load({"detect.count=7", "detect.count=8"})[0].params.get<int>("count"), 8);
}

TEST_F(Overrides, ChangingThePluginDropsItsParameters) {
  const auto stages = load({"detect.plugin=spin", "detect.ms=2"});
  EXPECT_EQ(stages[0].plugin, "spin");
  EXPECT_FALSE(stages[0].params.has("count"));
  EXPECT_EQ(stages[0].params.get<int>("ms"), 2);
}

TEST_F(Overrides, CostWeightEnabledAndNewTerm) {
  const auto stages = load({"plan.costs.distance.weight=5", "plan.costs.yaw.enabled=false",
                            "plan.costs.extra.plugin=yaw", "plan.costs.extra.weight=0.25"});
  EXPECT_EQ(stages[3].costs, (std::vector<std::string>{"distance(distance) x 5.0",
                                                       "yaw(yaw) x 0.5 [disabled]", "extra(yaw) x 0.25"}));
}

// The cost parameter reaches the term: the planner's breakdown shows it.
TEST_F(Overrides, CostParameterReachesTheTerm) {
  Pipeline p =
      Pipeline::load_string(registry_, kBasePipeline, "p.yaml", with({"plan.costs.distance.scale=3"}));
  const auto result = p.run({{"request", gopla::Payload::make(gopla::Request{})}});
  const auto& placement = result.find("plan.placement")->get<gopla::Placement>();
  // Pose x = 0.4 (the fifth): weight 2 * scale 3 * 0.4².
  const auto it = std::find_if(placement.candidates.begin(), placement.candidates.end(),
                               [](const gopla::Candidate& c) { return std::abs(c.pose.x - 0.4) < 1e-9; });
  ASSERT_NE(it, placement.candidates.end());
  ASSERT_FALSE(it->breakdown.empty());
  EXPECT_EQ(it->breakdown[0].first, "distance");
  EXPECT_NEAR(it->breakdown[0].second, 2 * 3 * 0.16, 1e-12);
}

TEST_F(Overrides, NotAnAssignment) {
  EXPECT_TRUE(OnlyError(validate({"detect.count"}), "--set:1:1", "'detect.count' is not STAGE.PARAM=VALUE"));
  EXPECT_TRUE(OnlyError(validate({"=3"}), "--set:1:1", "'=3' is not STAGE.PARAM=VALUE"));
}

TEST_F(Overrides, BadKeyShape) {
  for (const char* text : {"count=3", "detect..count=3", "plan.costs.distance=2", "plan.costs.a.b.c=1"}) {
    EXPECT_TRUE(OnlyError(validate({text}), "--set:1:1",
                          "is not STAGE.PARAM, STAGE.plugin, STAGE.costs.COST.FIELD or STAGE.SLOT.FIELD"))
        << text;
  }
}

TEST_F(Overrides, UnknownStage) {
  EXPECT_TRUE(OnlyError(validate({"detect.count=1", "detcet.count=3"}), "--set:2:1",
                        "no stage 'detcet' (stages: detect, translate, map, plan)"));
}

TEST_F(Overrides, WrongTypeIsReportedAtTheValue) {
  EXPECT_TRUE(OnlyError(validate({"detect.count=1", "plan.step=0.5", "detect.count=abc"}), "--set:3:14",
                        "stage 'detect': parameter 'count' must be int in [0, 100] (expected an integer, "
                        "got 'abc')"));
}

TEST_F(Overrides, UnknownParameterIsReportedAtTheOverride) {
  EXPECT_TRUE(OnlyError(validate({"detect.cuont=3"}), "--set:1:1",
                        "stage 'detect': plugin 'boxes' has no parameter 'cuont'; did you mean 'count'?"));
}

TEST_F(Overrides, OldParameterAfterPluginChange) {
  EXPECT_TRUE(OnlyError(validate({"detect.plugin=spin", "detect.count=1"}), "--set:2:1",
                        "plugin 'spin' has no parameter 'count'"));
}

TEST_F(Overrides, InvalidYamlValue) {
  EXPECT_TRUE(OnlyError(validate({"detect.count=[1, 2"}), "--set:1:14", "invalid value '[1, 2'"));
}

TEST_F(Overrides, EmptyPluginName) {
  EXPECT_TRUE(
      OnlyError(validate({"detect.plugin="}), "--set:1:15", "a plugin name must be a non-empty string"));
}

TEST_F(Overrides, UnknownPluginIsReportedAtTheValue) {
  EXPECT_TRUE(OnlyError(validate({"detect.plugin=boxs"}), "--set:1:15",
                        "unknown detector plugin 'boxs'; did you mean 'boxes'?"));
}

TEST_F(Overrides, CostParameterOutOfRange) {
  EXPECT_TRUE(OnlyError(validate({"plan.costs.distance.scale=-1"}), "--set:1:27",
                        "stage 'plan' cost 'distance': parameter 'scale' = -1.0 is out of range"));
}

TEST_F(Overrides, CostWeightMustBeANumber) {
  EXPECT_TRUE(OnlyError(validate({"plan.costs.yaw.weight=lots"}), "--set:1:23",
                        "parameter 'weight' must be double >= 0.0 (expected a number, got 'lots')"));
}

TEST_F(Overrides, MissingCostTermWithoutPlugin) {
  EXPECT_TRUE(OnlyError(validate({"plan.costs.extra.weight=2"}), "--set:1:1",
                        "stage 'plan' has no cost term 'extra' (cost terms: distance, yaw); add one with "
                        "plan.costs.extra.plugin=NAME"));
}

// Positions inside a list value are columns of the override text.
TEST_F(Overrides, ListElementIsReportedAtTheElement) {
  const char* typed =
      "gopla: 1\nstages:\n  - { id: t, kind: detector, plugin: typed, params: { seed: 1 } }\n";
  EXPECT_TRUE(OnlyError(validate({"t.seed=2", "t.weights=[1, x]"}, typed), "--set:2:15",
                        "element of 'weights' must be double (expected a number, got 'x')"));
}

TEST_F(Overrides, EveryBadOverrideIsReported) {
  const auto d = validate({"detect.count=abc", "nostage.x=1", "novalue", "plan.hypotheses=0"});
  EXPECT_TRUE(HasError(d, "--set:1:14", "parameter 'count' must be int"));
  EXPECT_TRUE(HasError(d, "--set:2:1", "no stage 'nostage'"));
  EXPECT_TRUE(HasError(d, "--set:3:1", "is not STAGE.PARAM=VALUE"));
  EXPECT_TRUE(HasError(d, "--set:4:17", "parameter 'hypotheses' = 0 is out of range"));
  EXPECT_EQ(d.error_count(), 4u) << d.str();
}

}  // namespace
}  // namespace gopla_test
