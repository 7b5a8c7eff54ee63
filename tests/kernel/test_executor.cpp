// The executor: order, timings, inputs, failures, cancellation and deadlines.
#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gopla/kernel/pipeline.hpp"
#include "gopla/types/detections.hpp"
#include "gopla/types/placement.hpp"
#include "gopla/types/request.hpp"
#include "gopla_test/fixture_plugins.hpp"
#include "support/pipelines.hpp"
#include "support/support.hpp"

namespace gopla_test {
namespace {

using gopla::Pipeline;
using gopla::RunInputs;
using gopla::RunOptions;
using Clock = std::chrono::steady_clock;

RunInputs request() {
  gopla::Request r;
  r.instruction = "put it left of the box";
  return {{"request", gopla::Payload::make(r)}};
}

std::vector<std::string> order(const gopla::RunResult& result) {
  std::vector<std::string> ids;
  for (const auto& t : result.timings) ids.push_back(t.id);
  return ids;
}

class Executor : public testing::Test {
 protected:
  Pipeline load(const std::string& text) { return Pipeline::load_string(registry_, text, "p.yaml"); }

  gopla::Registry registry_ = fixture_registry();
};

TEST_F(Executor, RunsTheHierarchy) {
  Pipeline p = load(kBasePipeline);
  const auto result = p.run(request());
  EXPECT_EQ(result.pipeline, "base");
  EXPECT_EQ(order(result), (std::vector<std::string>{"detect", "translate", "map", "plan"}));
  ASSERT_NE(result.find("detect.detections"), nullptr);
  EXPECT_EQ(result.find("detect.detections")->get<gopla::Detections>().items.size(), 3u);
  EXPECT_EQ(result.find("translate.plans")->get<gopla::Plans>().items.size(), 3u);
  EXPECT_EQ(result.find("map.affordance")->get<gopla::AffordanceField>().size(), 3);
  const auto* placement = result.find_type("gopla.Placement");
  ASSERT_NE(placement, nullptr);
  const auto& best = placement->get<gopla::Placement>();
  ASSERT_EQ(best.candidates.size(), 5u);
  // Cost 2·x² at yaw 0: the pose at the origin wins, candidates ascend.
  EXPECT_DOUBLE_EQ(best.best()->pose.x, 0.0);
  for (std::size_t i = 1; i < best.candidates.size(); ++i) {
    EXPECT_LE(best.candidates[i - 1].cost, best.candidates[i].cost);
  }
  ASSERT_EQ(best.cost_stats.size(), 2u);
  EXPECT_EQ(best.cost_stats[0].id, "distance");
  EXPECT_EQ(best.cost_stats[0].poses, 5);
  EXPECT_EQ(result.find("nothing.here"), nullptr);
}

TEST_F(Executor, ExplicitInputsDecideTheOrder) {
  // Written consumers first; each names its producers (`first` only the request:
  // left implicit, it would take the nearest stage written above it).
  Pipeline p = load(yaml(R"(
gopla: 1
stages:
  - id: last
    kind: detector
    plugin: refine
    inputs: { previous: middle }
  - id: middle
    kind: detector
    plugin: refine
    inputs: { previous: first }
  - id: first
    kind: detector
    plugin: refine
    inputs: [request]
)"));
  const auto result = p.run(request());
  EXPECT_EQ(order(result), (std::vector<std::string>{"first", "middle", "last"}));
  const auto& chain = result.find("last.detections")->get<gopla::Detections>();
  ASSERT_EQ(chain.items.size(), 3u);
  EXPECT_EQ(chain.items[0].class_name, "first");
  EXPECT_EQ(chain.items[1].class_name, "middle");
  EXPECT_EQ(chain.items[2].class_name, "last");
  // Outputs come in execution order too.
  ASSERT_EQ(result.outputs.size(), 3u);
  EXPECT_EQ(result.outputs[0].first, "first.detections");
}

TEST_F(Executor, ListedInputsPickTheNamedProducer) {
  Pipeline p = load(yaml(R"(
gopla: 1
stages:
  - { id: a, kind: detector, plugin: refine }
  - { id: b, kind: detector, plugin: refine }
  - { id: c, kind: detector, plugin: refine, inputs: [a] }
)"));
  const auto stages = p.stages();
  EXPECT_EQ(stages[2].inputs[1], (std::pair<std::string, std::string>{"previous", "a.detections"}));
  const auto result = p.run(request());
  EXPECT_EQ(result.find("c.detections")->get<gopla::Detections>().items.size(), 2u);  // a, c
}

TEST_F(Executor, TimingsPerStage) {
  Pipeline p = load(yaml(R"(
gopla: 1
stages:
  - { id: quick, kind: detector, plugin: spin }
  - { id: slow, kind: detector, plugin: spin, params: { ms: 30 } }
)"));
  const auto result = p.run(request());
  ASSERT_EQ(result.timings.size(), 2u);
  EXPECT_EQ(result.timings[1].id, "slow");
  EXPECT_EQ(result.timings[1].kind, "detector");
  EXPECT_EQ(result.timings[1].plugin, "spin");
  EXPECT_GE(result.timings[1].milliseconds, 30.0);
  EXPECT_GE(result.timings[0].milliseconds, 0.0);
  EXPECT_GE(result.total_milliseconds, result.timings[0].milliseconds + result.timings[1].milliseconds);
  const nlohmann::json j = result.to_json();
  EXPECT_EQ(j["timings"][1]["stage"], "slow");
  EXPECT_GE(j["timings"][1]["ms"].get<double>(), 30.0);
  EXPECT_TRUE(j["outputs"].contains("slow.detections"));
}

struct FailureCase {
  const char* fail;
  bool input_error;  // the run must throw InputError (else a plain Error)
  const char* message;
};

class StageFailure : public testing::TestWithParam<FailureCase> {};

TEST_P(StageFailure, NamesTheStageAndPlugin) {
  const gopla::Registry registry = fixture_registry();
  Pipeline p = Pipeline::load_string(
      registry,
      std::string("gopla: 1\nstages:\n  - { id: detect, kind: detector, plugin: boxes, params: { fail: ") +
          GetParam().fail + " } }\n");
  try {
    (void)p.run(request());
    FAIL() << "the stage did not fail";
  } catch (const gopla::InputError& e) {
    EXPECT_TRUE(GetParam().input_error) << e.what();
    EXPECT_STREQ(e.what(), GetParam().message);
  } catch (const gopla::Error& e) {
    EXPECT_FALSE(GetParam().input_error) << e.what();
    EXPECT_STREQ(e.what(), GetParam().message);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Executor, StageFailure,
    testing::Values(
        FailureCase{"error", false, "stage 'detect' (detector boxes) failed: boxes fell over"},
        FailureCase{"input", true, "stage 'detect' (detector boxes): boxes cannot read the scene"},
        FailureCase{"unknown", false, "stage 'detect' (detector boxes) failed with an unknown exception"}),
    [](const testing::TestParamInfo<FailureCase>& info) { return std::string(info.param.fail); });

TEST_F(Executor, CostTermFailureNamesStageAndTerm) {
  gopla::LoadOptions options;
  options.overrides = {{"plan.costs.distance.fail=true", 1}};
  Pipeline p = Pipeline::load_string(registry_, kBasePipeline, "p.yaml", options);
  try {
    (void)p.run(request());
    FAIL() << "the cost term did not fail";
  } catch (const gopla::Error& e) {
    EXPECT_STREQ(e.what(),
                 "stage 'plan' (planner grid) failed: cost 'distance' (distance): distance is broken");
  }
}

TEST_F(Executor, RunsAgainAfterAFailure) {
  Pipeline p = load(kBasePipeline);
  EXPECT_THROW((void)p.run({}), gopla::InputError);
  EXPECT_EQ(p.run(request()).timings.size(), 4u);
}

TEST_F(Executor, MissingRequest) {
  Pipeline p = load(kBasePipeline);
  try {
    (void)p.run({});
    FAIL();
  } catch (const gopla::InputError& e) {
    EXPECT_STREQ(e.what(), "the request lacks 'request' (gopla.Request)");
  }
}

TEST_F(Executor, RequestOfTheWrongType) {
  Pipeline p = load(kBasePipeline);
  try {
    (void)p.run({{"request", gopla::Payload::make(gopla::Detections{})}});
    FAIL();
  } catch (const gopla::InputError& e) {
    EXPECT_STREQ(e.what(), "request input 'request' must be gopla.Request, got gopla.Detections");
  }
}

TEST_F(Executor, CancelledBeforeTheRun) {
  Pipeline p = load(kBasePipeline);
  RunOptions options;
  options.cancel.cancel();
  try {
    (void)p.run(request(), options);
    FAIL();
  } catch (const gopla::CancelledError& e) {
    EXPECT_STREQ(e.what(), "stage 'detect': run cancelled");
  }
}

const char* kSpinForever =
    "gopla: 1\nstages:\n  - { id: wait, kind: detector, plugin: spin, params: { ms: 600000 } }\n";

TEST_F(Executor, CancelledFromAnotherThread) {
  Pipeline p = load(kSpinForever);
  RunOptions options;
  std::thread canceller([token = options.cancel] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    token.cancel();
  });
  const auto start = Clock::now();
  try {
    (void)p.run(request(), options);
    ADD_FAILURE() << "the run was not cancelled";
  } catch (const gopla::CancelledError& e) {
    EXPECT_STREQ(e.what(), "stage 'wait': run cancelled");
  }
  canceller.join();
  EXPECT_LT(Clock::now() - start, std::chrono::seconds(30));
}

TEST_F(Executor, Deadline) {
  Pipeline p = load(kSpinForever);
  RunOptions options;
  options.timeout = std::chrono::milliseconds(40);
  const auto start = Clock::now();
  try {
    (void)p.run(request(), options);
    FAIL() << "the deadline did not stop the run";
  } catch (const gopla::CancelledError& e) {
    EXPECT_STREQ(e.what(), "stage 'wait': deadline exceeded");
  }
  const auto elapsed = Clock::now() - start;
  EXPECT_GE(elapsed, std::chrono::milliseconds(40));
  EXPECT_LT(elapsed, std::chrono::seconds(30));
}

// A deadline that has passed stops the run before the next stage starts,
// even when the running stage never checks.
TEST_F(Executor, DeadlineBetweenStages) {
  Pipeline p = load(yaml(R"(
gopla: 1
stages:
  - { id: first, kind: detector, plugin: spin, params: { ms: 30, check: false } }
  - { id: second, kind: detector, plugin: refine }
)"));
  RunOptions options;
  options.timeout = std::chrono::milliseconds(5);
  try {
    (void)p.run(request(), options);
    FAIL() << "the deadline did not stop the run";
  } catch (const gopla::CancelledError& e) {
    EXPECT_STREQ(e.what(), "stage 'second': deadline exceeded");
  }
  EXPECT_EQ(order(p.run(request())), (std::vector<std::string>{"first", "second"}));  // no deadline now
}

TEST_F(Executor, StagesSummary) {
  const Pipeline p = load(kBasePipeline);
  const auto stages = p.stages();
  ASSERT_EQ(stages.size(), 4u);
  EXPECT_EQ(stages[3].id, "plan");
  EXPECT_EQ(stages[3].kind, "planner");
  EXPECT_EQ(stages[3].library, "(built in)");
  EXPECT_EQ(stages[3].inputs,
            (std::vector<std::pair<std::string, std::string>>{{"request", "request.request"},
                                                              {"detections", "detect.detections"},
                                                              {"plans", "translate.plans"},
                                                              {"affordance", "map.affordance"}}));
  EXPECT_EQ(stages[3].costs, (std::vector<std::string>{"distance(distance) x 2.0", "yaw(yaw) x 0.5"}));
}

TEST_F(Executor, ResultOutlivesThePipeline) {
  gopla::RunResult result;
  {
    Pipeline p = load(kBasePipeline);
    result = p.run(request());
  }
  EXPECT_EQ(result.find("detect.detections")->get<gopla::Detections>().items.size(), 3u);
  EXPECT_TRUE(result.to_json()["outputs"]["plan.placement"]["value"]["feasible"].get<bool>());
}

TEST_F(Executor, MovedPipelineStillRuns) {
  Pipeline a = load(kBasePipeline);
  Pipeline b = std::move(a);
  EXPECT_EQ(b.run(request()).timings.size(), 4u);
}

}  // namespace
}  // namespace gopla_test
