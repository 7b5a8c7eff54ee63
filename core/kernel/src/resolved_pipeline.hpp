// Internal: a validated pipeline, ready to be instantiated. Made by resolve().
#pragma once

#include <string>
#include <vector>

#include "gopla/kernel/pipeline_spec.hpp"
#include "gopla/kernel/registry.hpp"

namespace gopla::detail {

// The producer name that stands for the caller in `inputs:` (`request.NAME`:
// the source NAME handed to run()); a stage may not take it as its id.
inline constexpr const char* kCallerProducer = "request";

struct ResolvedCost {
  std::string id;
  SourceLocation where;  // of its entry under `costs:`
  const RegisteredPlugin* plugin = nullptr;
  double weight = 1.0;
  bool enabled = true;
  Params params;
};

// A nested stage of a slot its owner's plugin declares; plugin null: the slot is empty.
struct ResolvedNested {
  std::string slot;
  SourceLocation where;  // of its key, else of its owner
  const RegisteredPlugin* plugin = nullptr;
  Params params;
  std::vector<ResolvedNested> nested;  // its own plugin's slots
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
  std::vector<ResolvedNested> nested;  // one per slot of its plugin, in the descriptor's order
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

// Types the raw parameters of one stage, cost term or nested stage against
// its plugin's descriptor `d`; fills defaults. `owner` names it in messages.
Params convert_params(const std::vector<RawParam>& raw, const PluginDescriptor& d, const std::string& owner,
                      const SourceLocation& owner_at, Diagnostics& diagnostics);

// The names of the registered plugins of `kind`, sorted.
std::vector<std::string> plugin_names(const Registry& registry, const std::string& kind);

// The registered plugin `name` of `kind`, else null and an error at `where`
// listing that kind's plugins (with a suggestion when one is close).
const RegisteredPlugin* find_plugin(const Registry& registry, const std::string& kind,
                                    const std::string& name, const std::string& owner,
                                    const SourceLocation& where, Diagnostics& diagnostics);

// The nested stages of a stage, or of a nested stage, whose plugin is `d`:
// one per slot of d, from what is written under its name (`written`; a key
// that is no slot is reported as a field `what` lacks) or from its default.
// `stage_owner` ("stage 'translate'") and `prefix` ("" on the stage,
// "fallback." below its slot fallback) name them in messages.
std::vector<ResolvedNested> resolve_nested(const std::vector<NestedSpec>& written, const PluginDescriptor& d,
                                           const std::string& stage_owner, const std::string& prefix,
                                           const std::string& what, const SourceLocation& owner_at,
                                           const Registry& registry, Diagnostics& diagnostics, int depth = 0);

// Converts one raw value to the declared type; false (and a diagnostic) if it does not fit.
bool convert_value(const RawValue& raw, const ParamSpec& spec, const std::string& owner, Value& out,
                   Diagnostics& diagnostics);

}  // namespace gopla::detail
