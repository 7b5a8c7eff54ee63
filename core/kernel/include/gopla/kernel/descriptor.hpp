// What a plugin says about itself: kind, name, version, parameters, ports.
// Descriptors are data: the validator, `gopla plugins` and `gopla schema` read them.
#pragma once

#include <string>
#include <vector>

#include "gopla/kernel/param.hpp"

namespace gopla {

// The reserved kind of cost terms: they are not stages of the graph but are
// owned by a stage whose descriptor says `accepts_costs`.
inline constexpr const char* kCostKind = "cost";

// One named, typed input or output of a stage. `type` is a payload type name.
struct PortSpec {
  std::string name;
  std::string type;
  bool required = true;  // inputs only: may the stage run without it?
  std::string doc;
  // Inputs only: the caller hands it to run(). A pipeline without `sources:`
  // (and loaded without LoadOptions::sources) takes its sources from these.
  bool from_caller = false;
};

// A nested stage a plugin owns and calls itself (the fallback translator of
// `openai`): a plugin of `kind`, configured on the stage under `name`
// (`fallback: { plugin: rule_based, params: {...} }`, `fallback: none`),
// resolved, validated and constructed by the kernel like a stage, and handed
// to the plugin in StageConfig::nested. It is not a stage of the graph.
struct NestedSlot {
  std::string name;            // the key on the stage in YAML
  std::string kind;            // the kind its plugin must be (not `cost`)
  std::string default_plugin;  // used when the YAML names none; empty: the slot stays empty
  std::string doc;
};

struct PluginDescriptor {
  std::string name;     // unique within its kind; the `plugin:` of pipeline YAML
  std::string kind;     // "detector", "translator", "mapper", "planner", "cost", ...
  std::string version;  // semantic version of the plugin
  std::string doc;      // one line
  std::vector<ParamSpec> params;
  std::vector<PortSpec> inputs;
  std::vector<PortSpec> outputs;
  bool accepts_costs = false;  // may carry `costs:` in YAML (planners)
  std::vector<NestedSlot> nested;

  PluginDescriptor& param(ParamSpec spec) {
    params.push_back(std::move(spec));
    return *this;
  }
  PluginDescriptor& input(PortSpec port) {
    inputs.push_back(std::move(port));
    return *this;
  }
  // An input the caller provides (PortSpec::from_caller), not an earlier stage.
  PluginDescriptor& caller_input(PortSpec port) {
    port.from_caller = true;
    return input(std::move(port));
  }
  PluginDescriptor& output(PortSpec port) {
    outputs.push_back(std::move(port));
    return *this;
  }
  PluginDescriptor& nested_slot(NestedSlot slot) {
    nested.push_back(std::move(slot));
    return *this;
  }
  // Makes a declared input optional (e.g. a mapper that needs no plans).
  PluginDescriptor& optional_input(const std::string& port_name);

  [[nodiscard]] const ParamSpec* find_param(const std::string& param_name) const;
  [[nodiscard]] const PortSpec* find_input(const std::string& port_name) const;
  [[nodiscard]] const PortSpec* find_output(const std::string& port_name) const;
  [[nodiscard]] const NestedSlot* find_nested(const std::string& slot_name) const;
};

// A descriptor with its identity filled in; kind interfaces add their ports.
[[nodiscard]] PluginDescriptor describe_plugin(std::string kind, std::string name, std::string version,
                                               std::string doc);

}  // namespace gopla
