// Internal: a validated pipeline, ready to be instantiated. Made by resolve().
#pragma once

#include <string>
#include <vector>

#include "gopla/kernel/pipeline_spec.hpp"
#include "gopla/kernel/registry.hpp"

namespace gopla::detail {

inline constexpr const char* kRequestProducer = "request";

struct ResolvedCost {
  std::string id;
  SourceLocation where;  // of its entry under `costs:`
  const RegisteredPlugin* plugin = nullptr;
  double weight = 1.0;
  bool enabled = true;
  Params params;
};

// Where a stage's input comes from: a source port of the request
// (producer == -1) or an output of an earlier stage.
struct Wire {
  std::string port;           // consumer's input port
  int producer = -1;          // index into ResolvedPipeline::stages, -1 = request
  std::string producer_port;  // output port of the producer (or source name)
  bool connected = false;     // false: optional input left open
};

struct ResolvedStage {
  std::string id;
  SourceLocation where;  // of its entry under `stages:`
  const RegisteredPlugin* plugin = nullptr;
  Params params;
  std::vector<ResolvedCost> costs;
  std::vector<Wire> inputs;
};

struct ResolvedPipeline {
  std::string name;
  std::string file;
  std::vector<PortSpec> sources;      // ports the caller provides
  std::vector<ResolvedStage> stages;  // in execution (topological) order
};

// Types every value against the descriptors, wires the ports and orders the
// stages. Every problem goes into `diagnostics`; the result is only usable
// when no error was added.
ResolvedPipeline resolve(const PipelineSpec& spec, const Registry& registry,
                         const std::vector<PortSpec>& sources, Diagnostics& diagnostics);

// Converts one raw value to the declared type; false (and a diagnostic) if it does not fit.
bool convert_value(const RawValue& raw, const ParamSpec& spec, const std::string& owner, Value& out,
                   Diagnostics& diagnostics);

}  // namespace gopla::detail
