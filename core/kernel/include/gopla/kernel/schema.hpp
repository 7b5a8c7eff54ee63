// Machine-readable descriptions generated from the registered descriptors:
// the plugin listing of `gopla plugins --json` and the JSON Schema of
// pipeline YAML printed by `gopla schema` (checked in as schemas/pipeline.schema.json).
#pragma once

#include <nlohmann/json_fwd.hpp>

#include "gopla/kernel/registry.hpp"

namespace gopla {

// {"name", "kind", "version", "doc", "library", "params": [...], "inputs", "outputs", "accepts_costs"}
[[nodiscard]] nlohmann::json describe_plugin(const RegisteredPlugin& plugin);

// Array of describe_plugin(), sorted by kind then name.
[[nodiscard]] nlohmann::json describe_plugins(const Registry& registry);

// JSON Schema (draft-07) of a pipeline file for the plugins in `registry`.
[[nodiscard]] nlohmann::json pipeline_schema(const Registry& registry);

}  // namespace gopla
