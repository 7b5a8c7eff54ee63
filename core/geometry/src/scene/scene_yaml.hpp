// Private: a YAML file of a scene directory (camera.yaml, objects.yaml) read
// the one way both readers need: it must exist, stay within
// limits::kYamlBytes and parse, each failure an InputError naming the file
// (and line and column for a syntax error).
#pragma once

#include <filesystem>

#include <yaml-cpp/yaml.h>

namespace gopla::geometry::detail {

[[nodiscard]] YAML::Node load_scene_yaml(const std::filesystem::path& file);

}  // namespace gopla::geometry::detail
