// The embedding API: load a pipeline from YAML, validate it against the
// registry, instantiate its stages and run it on a request.
//
//   gopla::Registry registry;
//   gopla::PluginLoader(registry).load_search_path();
//   auto pipeline = gopla::Pipeline::load_file(registry, "pipelines/gopla.yaml");
//   gopla::RunInputs inputs{{"request", gopla::Payload::make(request)}};
//   gopla::RunResult result = pipeline.run(inputs);
#pragma once

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "gopla/kernel/pipeline_spec.hpp"
#include "gopla/kernel/registry.hpp"

namespace gopla {

struct LoadOptions {
  std::vector<Override> overrides;
  // What the caller will provide to run(): the graph's sources, unless the
  // pipeline declares its own `sources:`. Empty: the stages' caller inputs
  // (PortSpec::from_caller), one source per name.
  std::vector<PortSpec> sources;
};

struct RunResult;

struct RunOptions {
  CancellationToken cancel;
  std::optional<std::chrono::milliseconds> timeout;  // deadline from the start of run()
  // When set and a stage throws, receives what the stages before it produced
  // (timings and outputs) before the exception propagates: an infeasible
  // request can still be reported with its detections.
  RunResult* partial = nullptr;
};

using RunInputs = std::map<std::string, Payload>;

struct StageTiming {
  std::string id, kind, plugin;
  double milliseconds = 0;
};

struct RunResult {
  std::string pipeline;
  std::vector<StageTiming> timings;
  double total_milliseconds = 0;
  // Every stage output, "STAGE.PORT", in execution order.
  std::vector<std::pair<std::string, Payload>> outputs;

  // The output "STAGE.PORT", or null.
  [[nodiscard]] const Payload* find(std::string_view key) const;
  // The last output of the given type (e.g. the planner's placement), or null.
  [[nodiscard]] const Payload* find_type(std::string_view type) const;
  // {"pipeline", "timings": [{stage, kind, plugin, ms}], "total_ms",
  //  "outputs": {"STAGE.PORT": {"type", "value"}}}
  [[nodiscard]] nlohmann::json to_json() const;
};

// One nested stage as built, for listings.
struct NestedSummary {
  std::string slot;    // "fallback", "fallback.reference" below it
  std::string plugin;  // empty: the slot is empty
  Params params;
};

// One stage as built, for listings ("gopla validate --graph").
struct StageSummary {
  std::string id, kind, plugin, library;
  std::vector<std::pair<std::string, std::string>> inputs;  // port, "producer.port"
  std::vector<std::string> costs;                           // "id(plugin) x weight"
  Params params;
  std::vector<NestedSummary> nested{};  // each slot, a nested stage's own slots after it
};

class Pipeline {
 public:
  // Parse, validate, instantiate. Throws ValidationError carrying every problem
  // found; InputError or Error when a stage's constructor fails.
  static Pipeline load_file(const Registry& registry, const std::filesystem::path& file,
                            const LoadOptions& options = {});
  static Pipeline load_string(const Registry& registry, const std::string& yaml,
                              const std::string& name = "<string>", const LoadOptions& options = {});

  // Parse, validate and construct every stage and cost term (then drop them),
  // so that a constructor refusing its parameters is an error here too, at
  // the stage's place in the file; runs nothing. Returns every diagnostic.
  static Diagnostics validate_file(const Registry& registry, const std::filesystem::path& file,
                                   const LoadOptions& options = {});
  static Diagnostics validate_string(const Registry& registry, const std::string& yaml,
                                     const std::string& name = "<string>", const LoadOptions& options = {});

  Pipeline(Pipeline&&) noexcept;
  Pipeline& operator=(Pipeline&&) noexcept;
  ~Pipeline();

  // Runs every stage in order. One run at a time per Pipeline (others wait).
  // A stage's failure becomes an Error naming the stage and plugin; a
  // cancelled or timed-out run throws CancelledError.
  RunResult run(const RunInputs& inputs, const RunOptions& options = {});

  [[nodiscard]] const std::string& name() const;
  [[nodiscard]] std::vector<StageSummary> stages() const;

  struct Impl;  // opaque: the built graph and its stage objects

 private:
  explicit Pipeline(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace gopla
