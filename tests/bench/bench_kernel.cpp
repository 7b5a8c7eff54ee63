// Kernel overheads: parsing + validating a pipeline, building it, and the
// executor's per-stage dispatch cost (targets: < 5 ms for 10 stages; < 5 µs a stage).
#include <benchmark/benchmark.h>

#include <string>

#include <nlohmann/json.hpp>

#include "gopla/kernel/pipeline.hpp"
#include "gopla/kernel/registry.hpp"

namespace {

struct Token {
  long value = 0;
};
void gopla_payload_to_json(const Token& t, nlohmann::json& out) {
  out = t.value;
}

}  // namespace

namespace gopla {
GOPLA_PAYLOAD_TYPE(Token, "bench.Token");
}  // namespace gopla

namespace {

// A stage that adds one to its input token: the cheapest real work there is.
class Increment final : public gopla::Stage {
 public:
  explicit Increment(const gopla::StageConfig& config) : step_(config.params.get<int>("step")) {}
  static gopla::PluginDescriptor describe() {
    gopla::PluginDescriptor d;
    d.name = "increment";
    d.kind = "probe";
    d.version = "1.0.0";
    d.doc = "adds step to the token";
    d.param(gopla::ParamSpec::integer("step").def(1).range(-100, 100).describe("added"))
        .param(gopla::ParamSpec::real("scale").def(1.0).range(0.0, 10.0).describe("unused"))
        .param(gopla::ParamSpec::enumeration("mode", {"fast", "slow"}).def("fast").describe("unused"))
        .input({"token", "bench.Token", false, "previous token"})
        .output({"token", "bench.Token", true, "next token"});
    return d;
  }
  void run(gopla::StageIO& io, gopla::RunContext& /*ctx*/) override {
    const auto* in = io.optional_input<Token>("token");
    io.output("token", Token{(in != nullptr ? in->value : 0) + step_});
  }

 private:
  long step_;
};

gopla::Registry& registry() {
  static gopla::Registry r = [] {
    gopla::Registry reg;
    reg.add_type<Increment>();
    return reg;
  }();
  return r;
}

std::string chain_yaml(int stages) {
  std::string yaml = "gopla: 1\nname: chain\nstages:\n";
  for (int i = 0; i < stages; ++i) {
    yaml += "  - id: s" + std::to_string(i) +
            "\n    kind: probe\n    plugin: increment\n    params: { step: 1, scale: 0.5, mode: fast }\n";
  }
  return yaml;
}

const gopla::LoadOptions& no_sources() {
  static gopla::LoadOptions options = [] {
    gopla::LoadOptions o;
    o.sources.clear();
    return o;
  }();
  return options;
}

void BM_ValidatePipeline10(benchmark::State& state) {
  const std::string yaml = chain_yaml(10);
  for (auto _ : state) {
    auto diagnostics = gopla::Pipeline::validate_string(registry(), yaml, "chain.yaml", no_sources());
    benchmark::DoNotOptimize(diagnostics);
  }
}
BENCHMARK(BM_ValidatePipeline10)->Unit(benchmark::kMicrosecond);

void BM_LoadPipeline10(benchmark::State& state) {
  const std::string yaml = chain_yaml(10);
  for (auto _ : state) {
    auto pipeline = gopla::Pipeline::load_string(registry(), yaml, "chain.yaml", no_sources());
    benchmark::DoNotOptimize(pipeline);
  }
}
BENCHMARK(BM_LoadPipeline10)->Unit(benchmark::kMicrosecond);

// Time per stage of running a chain of trivial stages; the counter
// `per_stage` is the dispatch overhead the executor adds to each stage.
void BM_StageDispatch(benchmark::State& state) {
  const int stages = static_cast<int>(state.range(0));
  auto pipeline = gopla::Pipeline::load_string(registry(), chain_yaml(stages), "chain.yaml", no_sources());
  for (auto _ : state) {
    auto result = pipeline.run({});
    benchmark::DoNotOptimize(result);
  }
  // Seconds per stage (printed with an SI prefix, e.g. 350n = 350 ns).
  state.counters["per_stage"] = benchmark::Counter(static_cast<double>(state.iterations()) * stages,
                                                   benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_StageDispatch)->Arg(10)->Arg(100)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
