// Internal to the kernel: what the pipeline parser (pipeline_spec.cpp), its
// `extends:` merging (pipeline_extends.cpp) and its `--set` overrides
// (pipeline_overrides.cpp) share.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "gopla/kernel/pipeline_spec.hpp"

namespace gopla::detail {

// Sets `param` in `params`: replaces the parameter of the same name, else appends it.
void set_raw_param(std::vector<RawParam>& params, RawParam param);

// Merges a pipeline's own stages into `base`, the stages of the pipeline it
// extends (`base_name`, for messages): a stage of a new id is appended, one
// with `remove` dropped, any other merged into the base's stage of its id.
void merge_extended_stages(std::vector<StageSpec>& base, const std::vector<StageSpec>& own,
                           const std::string& base_name, Diagnostics& diag);

// One YAML value as the parser reads a parameter (bounded in depth and size;
// relative paths against `base_dir`; locations in `file`).
[[nodiscard]] RawValue raw_value(const YAML::Node& node, Diagnostics& diagnostics, const std::string& file,
                                 const std::filesystem::path& base_dir);

}  // namespace gopla::detail
