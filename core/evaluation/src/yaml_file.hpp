// The evaluation's YAML readers (the real cases, the colour annotation):
// loading a file with its size bounded, and a node's position, so that every
// refusal names the file, line and column the same way.
#pragma once

#include <filesystem>
#include <string>

#include <yaml-cpp/yaml.h>

namespace gopla::evaluation::detail {

// "FILE:LINE:COL: error: " for the node.
[[nodiscard]] std::string yaml_at(const std::filesystem::path& file, const YAML::Node& node);

// The file's YAML; InputError "FILE: cannot read the WHAT" for a missing or
// unreadable file, "FILE:LINE:COL: error: invalid YAML: ..." for bad syntax,
// and the input limit's refusal for a file too large.
[[nodiscard]] YAML::Node load_yaml_file(const std::filesystem::path& file, const std::string& what);

}  // namespace gopla::evaluation::detail
