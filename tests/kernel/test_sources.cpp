// A pipeline's sources: derived from the inputs its stages take from the
// caller, or declared with `sources:` or LoadOptions (the data-generation
// pipelines hand each run a job).
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gopla/kernel/pipeline.hpp"
#include "gopla/types/detections.hpp"
#include "gopla/types/request.hpp"
#include "gopla_test/fixture_plugins.hpp"
#include "support/support.hpp"

namespace gopla_test {
namespace {

// The payloads of the probe stages below: types the kernel knows nothing of.
struct Token {
  int value = 0;
};
struct Sum {
  int value = 0;
};
void gopla_payload_to_json(const Token& t, nlohmann::json& out) {
  out = t.value;
}
void gopla_payload_to_json(const Sum& t, nlohmann::json& out) {
  out = t.value;
}

}  // namespace
}  // namespace gopla_test

namespace gopla {
GOPLA_PAYLOAD_TYPE(gopla_test::Token, "test.Token");
GOPLA_PAYLOAD_TYPE(gopla_test::Sum, "test.Sum");
}  // namespace gopla

namespace gopla_test {
namespace {

gopla::PluginDescriptor probe(const char* name) {
  return gopla::describe_plugin("probe", name, "1.0.0", "a probe of the sources");
}

// Takes its token `seed` from the caller and passes on seed + 1.
class Emit final : public gopla::Stage {
 public:
  explicit Emit(const gopla::StageConfig& /*config*/) {}
  static gopla::PluginDescriptor describe() {
    return probe("emit")
        .caller_input(gopla::typed_port<Token>("seed", "the caller's token"))
        .output(gopla::typed_port<Sum>("sum", "seed + 1"));
  }
  void run(gopla::StageIO& io, gopla::RunContext& /*ctx*/) override {
    io.output("sum", Sum{io.input<Token>("seed").value + 1});
  }
};

// Adds the caller's `seed` to the sum of an earlier stage.
class Add final : public gopla::Stage {
 public:
  explicit Add(const gopla::StageConfig& /*config*/) {}
  static gopla::PluginDescriptor describe() {
    return probe("add")
        .caller_input(gopla::typed_port<Token>("seed", "the caller's token"))
        .input(gopla::typed_port<Sum>("sum", "an earlier sum"))
        .output(gopla::typed_port<Sum>("sum", "sum + seed"));
  }
  void run(gopla::StageIO& io, gopla::RunContext& /*ctx*/) override {
    io.output("sum", Sum{io.input<Sum>("sum").value + io.input<Token>("seed").value});
  }
};

// A caller input named like Emit's, of another type.
class Clash final : public gopla::Stage {
 public:
  explicit Clash(const gopla::StageConfig& /*config*/) {}
  static gopla::PluginDescriptor describe() {
    return probe("clash").caller_input({"seed", "test.Other", true, "not a token"});
  }
  void run(gopla::StageIO& /*io*/, gopla::RunContext& /*ctx*/) override {}
};

// No inputs: starts a chain by itself.
class Zero final : public gopla::Stage {
 public:
  explicit Zero(const gopla::StageConfig& /*config*/) {}
  static gopla::PluginDescriptor describe() {
    return probe("zero").output(gopla::typed_port<Token>("token", "0"));
  }
  void run(gopla::StageIO& io, gopla::RunContext& /*ctx*/) override { io.output("token", Token{0}); }
};

// Token + 1, from an earlier stage only.
class Step final : public gopla::Stage {
 public:
  explicit Step(const gopla::StageConfig& /*config*/) {}
  static gopla::PluginDescriptor describe() {
    return probe("step")
        .input(gopla::typed_port<Token>("token", "an earlier token"))
        .output(gopla::typed_port<Token>("token", "token + 1"));
  }
  void run(gopla::StageIO& io, gopla::RunContext& /*ctx*/) override {
    io.output("token", Token{io.input<Token>("token").value + 1});
  }
};

gopla::Registry probe_registry() {
  gopla::Registry registry;
  registry.add_type<Emit>();
  registry.add_type<Add>();
  registry.add_type<Clash>();
  registry.add_type<Zero>();
  registry.add_type<Step>();
  return registry;
}

gopla::Payload token(int value) {
  return gopla::Payload::make(Token{value});
}

// The value of the output `key` (a Token or a Sum), or -1 when there is none.
template <typename T>
int value_at(const gopla::RunResult& result, std::string_view key) {
  const gopla::Payload* p = result.find(key);
  return p == nullptr ? -1 : p->get<T>().value;
}

constexpr const char* kDeclared =
    "gopla: 1\n"
    "name: declared\n"
    "sources: { frame_request: gopla.Request }\n"
    "stages:\n"
    "  - { id: detect, kind: detector, plugin: boxes }\n";

gopla::Payload request() {
  gopla::Request r;
  r.instruction = "put it left of the box";
  return gopla::Payload::make(r);
}

TEST(Sources, WithoutSourcesTheStagesCallerInputsAreTheSources) {
  const gopla::Registry registry = probe_registry();
  const std::string pipeline = yaml(R"(
gopla: 1
stages:
  - { id: emit, kind: probe, plugin: emit }
  - { id: add, kind: probe, plugin: add }
)");
  EXPECT_TRUE(Clean(gopla::Pipeline::validate_string(registry, pipeline, "p.yaml")));
  gopla::Pipeline p = gopla::Pipeline::load_string(registry, pipeline, "p.yaml");
  const gopla::RunResult result = p.run({{"seed", token(5)}});  // one source feeds both stages
  EXPECT_EQ(value_at<Sum>(result, "emit.sum"), 6);
  EXPECT_EQ(value_at<Sum>(result, "add.sum"), 11);
  for (const gopla::StageSummary& s : p.stages()) {
    for (const auto& [port, producer] : s.inputs) {
      if (port == "seed") {
        EXPECT_EQ(producer, "request.seed") << s.id;
      }
    }
  }
  try {
    (void)p.run({});
    FAIL() << "ran without its source";
  } catch (const gopla::InputError& e) {
    EXPECT_STREQ(e.what(), "the request lacks 'seed' (test.Token)");
  }
}

TEST(Sources, ThePlacementKindsTakeTheirRequestFromTheCaller) {
  const gopla::Registry registry = fixture_registry();
  gopla::Pipeline p = gopla::Pipeline::load_string(
      registry, "gopla: 1\nstages:\n  - { id: detect, kind: detector, plugin: boxes }\n", "p.yaml");
  const gopla::RunResult result = p.run({{"request", request()}});
  ASSERT_NE(result.find("detect.detections"), nullptr);
  EXPECT_FALSE(result.find("detect.detections")->get<gopla::Detections>().items.empty());
}

TEST(Sources, ExplicitSourcesWinOverTheCallerInputs) {
  const gopla::Registry registry = probe_registry();
  // From LoadOptions: the caller's names, matched to the inputs by type.
  gopla::LoadOptions options;
  options.sources = {{"start", "test.Token", true, "given by the test"}};
  gopla::Pipeline p = gopla::Pipeline::load_string(
      registry, "gopla: 1\nstages:\n  - { id: emit, kind: probe, plugin: emit }\n", "p.yaml", options);
  EXPECT_EQ(value_at<Sum>(p.run({{"start", token(2)}}), "emit.sum"), 3);
  EXPECT_THROW((void)p.run({{"seed", token(2)}}), gopla::InputError);
  // From the file, which wins over LoadOptions too.
  gopla::Pipeline declared = gopla::Pipeline::load_string(
      registry,
      "gopla: 1\nsources: { first: test.Token }\nstages:\n  - { id: emit, kind: probe, plugin: emit }\n",
      "p.yaml", options);
  EXPECT_EQ(value_at<Sum>(declared.run({{"first", token(7)}}), "emit.sum"), 8);
  EXPECT_THROW((void)declared.run({{"start", token(7)}}), gopla::InputError);
}

TEST(Sources, OneCallerInputNameWithTwoTypesIsAnError) {
  const gopla::Registry registry = probe_registry();
  const gopla::Diagnostics d = gopla::Pipeline::validate_string(registry, yaml(R"(
gopla: 1
stages:
  - { id: emit, kind: probe, plugin: emit }
  - { id: clash, kind: probe, plugin: clash }
)"),
                                                                "p.yaml");
  EXPECT_TRUE(OnlyError(d, "p.yaml:4:5",
                        "stage 'clash': caller input 'seed' is test.Other, but stage 'emit' (p.yaml:3:5) "
                        "takes it as test.Token; declare the pipeline's 'sources:'"));
  // Declared sources settle it: each input takes the source of its type.
  EXPECT_TRUE(Clean(gopla::Pipeline::validate_string(registry, yaml(R"(
gopla: 1
sources: { seed: test.Token, other: test.Other }
stages:
  - { id: emit, kind: probe, plugin: emit }
  - { id: clash, kind: probe, plugin: clash }
)"),
                                                     "p.yaml")));
}

TEST(Sources, APipelineWithoutCallerInputsHasNoSources) {
  const gopla::Registry registry = probe_registry();
  gopla::Pipeline p = gopla::Pipeline::load_string(registry, yaml(R"(
gopla: 1
stages:
  - { id: zero, kind: probe, plugin: zero }
  - { id: step, kind: probe, plugin: step }
)"),
                                                   "p.yaml");
  EXPECT_EQ(value_at<Token>(p.run({}), "step.token"), 1);
  // An input the caller does not provide still needs a producer.
  EXPECT_TRUE(
      OnlyError(gopla::Pipeline::validate_string(
                    registry, "gopla: 1\nstages:\n  - { id: step, kind: probe, plugin: step }\n", "p.yaml"),
                "p.yaml:3:5",
                "stage 'step': input 'token' (test.Token) has no producer: no earlier stage outputs "
                "test.Token and the request does not carry it"));
}

TEST(Sources, DeclaredSourcesReplaceTheRequest) {
  const gopla::Registry registry = fixture_registry();
  gopla::Pipeline p = gopla::Pipeline::load_string(registry, kDeclared, "p.yaml");
  const gopla::RunResult result = p.run({{"frame_request", request()}});
  ASSERT_NE(result.find("detect.detections"), nullptr);
  EXPECT_FALSE(result.find("detect.detections")->get<gopla::Detections>().items.empty());
}

TEST(Sources, AStageNeedingAnUndeclaredTypeHasNoProducer) {
  const gopla::Registry registry = fixture_registry();
  const gopla::Diagnostics d = gopla::Pipeline::validate_string(
      registry,
      "gopla: 1\nsources: { job: some.Job }\nstages:\n  - { id: detect, kind: detector, plugin: boxes }\n",
      "p.yaml");
  EXPECT_NE(
      d.str().find("p.yaml:4:5: error: stage 'detect': input 'request' (gopla.Request) has no producer"),
      std::string::npos)
      << d.str();
}

TEST(Sources, MalformedSourcesAreReportedWithTheirLine) {
  const gopla::Registry registry = fixture_registry();
  const gopla::Diagnostics d = gopla::Pipeline::validate_string(
      registry, "gopla: 1\nsources: [job]\nstages:\n  - { id: detect, kind: detector, plugin: boxes }\n",
      "p.yaml");
  EXPECT_NE(d.str().find("p.yaml:2:10: error: 'sources' must be a map of NAME: PAYLOAD_TYPE"),
            std::string::npos)
      << d.str();
}

TEST(Sources, ExtendsInheritsTheBaseSources) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "gopla-test-sources";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "base.yaml") << kDeclared;
  std::ofstream(dir / "child.yaml") << "gopla: 1\nextends: base.yaml\nname: child\nstages:\n"
                                       "  - { id: detect, params: { count: 2 } }\n";
  const gopla::Registry registry = fixture_registry();
  gopla::Pipeline p = gopla::Pipeline::load_file(registry, dir / "child.yaml");
  EXPECT_EQ(
      p.run({{"frame_request", request()}}).find("detect.detections")->get<gopla::Detections>().items.size(),
      2u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gopla_test
