// Private: the scene readers behind read_scene, and objects.yaml.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "gopla/geometry/scene_io.hpp"

namespace gopla::geometry::detail {

struct SceneFrame {
  Frame frame;
  int support_instance = 0;  // 0 = unknown
};

struct ClassNames {
  std::map<int, std::string> classes;
  std::map<int, int> lines;  // id -> 1-based line in the file, for messages
  int support = 0;           // `support: id`, 0 = none
  bool found = false;        // false: keyed by scene names, but not by this one
};

// A flat `id: class` map (plus optional `support: id`), or such a map under the
// key `scene_name`. Throws InputError naming file and line.
[[nodiscard]] ClassNames read_objects_yaml(const std::filesystem::path& file, const std::string& scene_name);

// Every id named in `names` must have a pixel in `instances`.
void check_classes_present(const ClassNames& names, const InstanceImage& instances,
                           const std::filesystem::path& objects_file, const std::string& instances_what);

// The finish of every scene: back-projected (InputError when no depth is
// usable), the support plane fitted when asked.
[[nodiscard]] Scene finish_scene(Frame frame, int support_instance, std::string source, bool fit_support);

[[nodiscard]] SceneFrame read_scene_directory(const std::filesystem::path& dir,
                                              const SceneReadOptions& options);
[[nodiscard]] SceneFrame read_scene_pcd(const std::filesystem::path& file, const SceneReadOptions& options);

}  // namespace gopla::geometry::detail
