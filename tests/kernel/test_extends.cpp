// `extends:` — ablations as small files over a base pipeline: overriding
// parameters and plugins, removing stages and cost terms, and errors that
// point into the right file.
#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gopla/kernel/pipeline.hpp"
#include "gopla_test/fixture_plugins.hpp"
#include "support/pipelines.hpp"
#include "support/support.hpp"

namespace gopla_test {
namespace {

namespace fs = std::filesystem;
using gopla::Pipeline;
using gopla::StageSummary;

class Extends : public testing::Test {
 protected:
  void SetUp() override { base_ = dir_.write("base.yaml", kBasePipeline); }

  // Writes an ablation of base.yaml (line 1 `gopla: 1`, line 2 `extends: base.yaml`,
  // line 3 `stages:`, then `stages`) and returns its path.
  fs::path child(const std::string& stages, const std::string& name = "child.yaml") {
    return dir_.write(name, "gopla: 1\nextends: base.yaml\nstages:\n" + stages);
  }

  std::string at(const fs::path& file, int line, int column) const {
    return file.string() + ":" + std::to_string(line) + ":" + std::to_string(column);
  }

  static const StageSummary& stage(const std::vector<StageSummary>& stages, const std::string& id) {
    auto it = std::find_if(stages.begin(), stages.end(), [&](const StageSummary& s) { return s.id == id; });
    if (it == stages.end()) throw std::runtime_error("no stage " + id);
    return *it;
  }

  static std::vector<std::string> ids(const std::vector<StageSummary>& stages) {
    std::vector<std::string> out;
    for (const auto& s : stages) out.push_back(s.id);
    return out;
  }

  TempDir dir_;
  fs::path base_;
  gopla::Registry registry_ = fixture_registry();
};

TEST_F(Extends, BaseAloneIsClean) {
  EXPECT_TRUE(Clean(Pipeline::validate_file(registry_, base_)));
}

TEST_F(Extends, OverridesParametersAndKeepsTheRest) {
  const auto file = child("  - id: detect\n    params: { count: 7 }\n");
  const Pipeline p = Pipeline::load_file(registry_, file);
  const auto stages = p.stages();
  EXPECT_EQ(ids(stages), (std::vector<std::string>{"detect", "translate", "map", "plan"}));
  EXPECT_EQ(stage(stages, "detect").params.get<int>("count"), 7);
  EXPECT_EQ(stage(stages, "detect").plugin, "boxes");
  EXPECT_EQ(stage(stages, "plan").params.get<int>("hypotheses"), 5);
  EXPECT_EQ(stage(stages, "plan").costs,
            (std::vector<std::string>{"distance(distance) x 2.0", "yaw(yaw) x 0.5"}));
  EXPECT_EQ(p.name(), "base");  // inherited: the ablation names none
}

TEST_F(Extends, OwnNameWins) {
  const auto file = dir_.write("named.yaml", "gopla: 1\nname: ablation\nextends: base.yaml\nstages: []\n");
  EXPECT_EQ(Pipeline::load_file(registry_, file).name(), "ablation");
}

TEST_F(Extends, ChangingThePluginDropsTheOldParameters) {
  // `count` of the base's boxes means nothing to spin: carried over, it would be an error.
  const auto file = child("  - { id: detect, plugin: spin, params: { ms: 1 } }\n");
  const auto stages = Pipeline::load_file(registry_, file).stages();
  const auto& detect = stage(stages, "detect");
  EXPECT_EQ(detect.plugin, "spin");
  EXPECT_FALSE(detect.params.has("count"));
  EXPECT_EQ(detect.params.get<int>("ms"), 1);
}

TEST_F(Extends, RemovesAStage) {
  const auto file = child("  - { id: plan, remove: true }\n");
  EXPECT_EQ(ids(Pipeline::load_file(registry_, file).stages()),
            (std::vector<std::string>{"detect", "translate", "map"}));
}

TEST_F(Extends, AddsAStage) {
  const auto file = child("  - { id: extra, kind: detector, plugin: refine }\n");
  const auto stages = Pipeline::load_file(registry_, file).stages();
  EXPECT_EQ(stages.back().id, "extra");
  EXPECT_EQ(stage(stages, "extra").inputs,
            (std::vector<std::pair<std::string, std::string>>{{"request", "request.request"},
                                                              {"previous", "detect.detections"}}));
}

TEST_F(Extends, RemovesACostTerm) {
  const auto file = child("  - id: plan\n    costs:\n      - { id: yaw, remove: true }\n");
  EXPECT_EQ(stage(Pipeline::load_file(registry_, file).stages(), "plan").costs,
            (std::vector<std::string>{"distance(distance) x 2.0"}));
}

TEST_F(Extends, OverridesAndDisablesCostTerms) {
  const auto file = child(
      "  - id: plan\n    costs:\n      - { plugin: distance, weight: 9, params: { scale: 3 } }\n"
      "      - { id: yaw, enabled: false }\n      - { id: yaw2, plugin: yaw }\n");
  EXPECT_EQ(
      stage(Pipeline::load_file(registry_, file).stages(), "plan").costs,
      (std::vector<std::string>{"distance(distance) x 9.0", "yaw(yaw) x 0.5 [disabled]", "yaw2(yaw) x 1.0"}));
}

TEST_F(Extends, ChainOfThreeFiles) {
  child("  - id: detect\n    params: { count: 7 }\n", "middle.yaml");
  const auto top = dir_.write("top.yaml",
                              "gopla: 1\nextends: middle.yaml\nstages:\n  - id: plan\n"
                              "    params: { step: 0.25 }\n");
  const auto stages = Pipeline::load_file(registry_, top).stages();
  EXPECT_EQ(stage(stages, "detect").params.get<int>("count"), 7);
  EXPECT_EQ(stage(stages, "plan").params.get<int>("hypotheses"), 5);
  EXPECT_DOUBLE_EQ(stage(stages, "plan").params.get<double>("step"), 0.25);
}

// `extends` and path parameters resolve against the file that wrote them.
TEST_F(Extends, RelativePathsFollowTheirFile) {
  dir_.write("typed.yaml",
             "gopla: 1\nstages:\n  - id: t\n    kind: detector\n    plugin: typed\n"
             "    params: { seed: 1, model: weights.bin }\n");
  const auto inherits = dir_.write("sub/inherits.yaml", "gopla: 1\nextends: ../typed.yaml\nstages: []\n");
  const auto overrides = dir_.write("sub/overrides.yaml",
                                    "gopla: 1\nextends: ../typed.yaml\nstages:\n"
                                    "  - { id: t, params: { model: local.bin } }\n");
  const auto model = [&](const fs::path& file) {
    return fs::path(Pipeline::load_file(registry_, file).stages().at(0).params.get<std::string>("model"));
  };
  EXPECT_EQ(model(inherits), (dir_.path() / "weights.bin").lexically_normal());
  EXPECT_EQ(model(overrides), (dir_.path() / "sub" / "local.bin").lexically_normal());
}

TEST_F(Extends, CommandLineOverridesComeLast) {
  const auto file = child("  - id: detect\n    params: { count: 7 }\n");
  gopla::LoadOptions options;
  options.overrides = {{"detect.count=9", 1}};
  EXPECT_EQ(stage(Pipeline::load_file(registry_, file, options).stages(), "detect").params.get<int>("count"),
            9);
}

TEST_F(Extends, ErrorInTheAblationPointsIntoIt) {
  const auto file = child("  - id: detect\n    params: { cuont: 7 }\n");
  EXPECT_TRUE(OnlyError(Pipeline::validate_file(registry_, file), at(file, 5, 15),
                        "plugin 'boxes' has no parameter 'cuont'"));
}

TEST_F(Extends, RemovingAMissingStage) {
  const auto file = child("  - { id: nope, remove: true }\n");
  EXPECT_TRUE(OnlyError(Pipeline::validate_file(registry_, file), at(file, 4, 11),
                        "cannot remove stage 'nope': 'base.yaml' has no such stage"));
}

TEST_F(Extends, RemovingAMissingCostTerm) {
  const auto file = child("  - id: plan\n    costs:\n      - { id: nope, remove: true }\n");
  EXPECT_TRUE(OnlyError(Pipeline::validate_file(registry_, file), at(file, 6, 9),
                        "cannot remove cost term 'nope': stage 'plan' of the extended pipeline has no "
                        "such cost term"));
}

TEST_F(Extends, NewStageNeedsKindAndPlugin) {
  const auto file = child("  - { id: extra, plugin: refine }\n");
  EXPECT_TRUE(
      OnlyError(Pipeline::validate_file(registry_, file), at(file, 4, 5), "stage 'extra': missing 'kind'"));
}

// The base's stages keep their own positions: a consequence of a removal is
// reported where the affected stage is written.
TEST_F(Extends, RemovingAProducerIsReportedAtTheConsumers) {
  const auto file = child("  - { id: translate, remove: true }\n");
  const auto d = Pipeline::validate_file(registry_, file);
  EXPECT_TRUE(HasError(d, at(base_, 11, 5), "stage 'map': input 'plans' (gopla.Plans) has no producer"));
  EXPECT_TRUE(HasError(d, at(base_, 14, 5), "stage 'plan': input 'plans' (gopla.Plans) has no producer"));
  EXPECT_EQ(d.error_count(), 2u) << d.str();
}

TEST_F(Extends, MissingBaseIsReportedAtTheExtendsLine) {
  const auto file = dir_.write("orphan.yaml", "gopla: 1\nextends: nope.yaml\nstages: []\n");
  EXPECT_TRUE(OnlyError(Pipeline::validate_file(registry_, file), at(file, 2, 10),
                        "extended pipeline '" + (dir_.path() / "nope.yaml").string() + "' not found"));
}

TEST_F(Extends, ExtendsMustBeAString) {
  const auto file = dir_.write("list.yaml", "gopla: 1\nextends: [base.yaml]\nstages: []\n");
  EXPECT_TRUE(OnlyError(Pipeline::validate_file(registry_, file), at(file, 2, 10),
                        "'extends' must be a non-empty string"));
}

TEST_F(Extends, StructuralErrorInTheBasePointsIntoTheBase) {
  const auto broken = dir_.write("broken.yaml", "gopla: 1\nauthor: me\nstages: []\n");
  const auto file = dir_.write("uses_broken.yaml", "gopla: 1\nextends: broken.yaml\nstages: []\n");
  const auto d = Pipeline::validate_file(registry_, file);
  EXPECT_TRUE(HasError(d, at(broken, 2, 1), "unknown field 'author' in a pipeline"));
  EXPECT_TRUE(HasError(d, at(file, 2, 10), "extended pipeline '" + broken.string() + "' is invalid"));
  EXPECT_EQ(d.error_count(), 2u) << d.str();
}

TEST_F(Extends, YamlErrorInTheBasePointsIntoTheBase) {
  const auto broken = dir_.write("broken.yaml", "gopla: 1\nstages: [\n");
  const auto file = dir_.write("uses_broken.yaml", "gopla: 1\nextends: broken.yaml\nstages: []\n");
  const auto d = Pipeline::validate_file(registry_, file);
  EXPECT_TRUE(HasError(d, at(broken, 3, 1), "invalid YAML"));
  EXPECT_TRUE(HasError(d, at(file, 2, 10), "extended pipeline '" + broken.string() + "' is invalid"));
  EXPECT_EQ(d.error_count(), 2u) << d.str();
}

TEST_F(Extends, SemanticErrorInTheBasePointsIntoTheBase) {
  const auto broken =
      dir_.write("broken.yaml", "gopla: 1\nstages:\n  - id: detect\n    kind: detector\n    plugin: boxs\n");
  const auto file = dir_.write("uses_broken.yaml", "gopla: 1\nextends: broken.yaml\nstages: []\n");
  EXPECT_TRUE(OnlyError(Pipeline::validate_file(registry_, file), at(broken, 5, 13),
                        "unknown detector plugin 'boxs'; did you mean 'boxes'?"));
}

TEST_F(Extends, Cycle) {
  const auto a = dir_.write("a.yaml", "gopla: 1\nextends: b.yaml\nstages: []\n");
  const auto b = dir_.write("b.yaml", "gopla: 1\nextends: a.yaml\nstages: []\n");
  const auto d = Pipeline::validate_file(registry_, a);
  EXPECT_TRUE(HasError(d, at(b, 2, 10), "'extends' forms a cycle through " + a.string())) << d.str();
  EXPECT_TRUE(HasError(d, at(a, 2, 10), "extended pipeline '" + b.string() + "' is invalid"));
}

TEST_F(Extends, MissingTopLevelFile) {
  const auto missing = dir_.path() / "absent.yaml";
  EXPECT_TRUE(OnlyError(Pipeline::validate_file(registry_, missing), missing.string() + ":1:1",
                        "pipeline file not found"));
  EXPECT_THROW((void)Pipeline::load_file(registry_, missing), gopla::ValidationError);
}

}  // namespace
}  // namespace gopla_test
