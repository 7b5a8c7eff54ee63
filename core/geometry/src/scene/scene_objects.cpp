// objects.yaml: instance id -> class name, flat or keyed by scene name.
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "gopla/kernel/error.hpp"
#include "scene/scene_readers.hpp"
#include "scene/scene_yaml.hpp"

namespace gopla::geometry::detail {
namespace {

std::string where(const std::filesystem::path& file, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  return file.string() + (m.is_null()
                              ? std::string()
                              : ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1));
}

bool parse_int(const std::string& text, int& out) {
  try {
    std::size_t used = 0;
    out = std::stoi(text, &used);
    return used == text.size();
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

ClassNames read_objects_yaml(const std::filesystem::path& file, const std::string& scene_name) {
  const YAML::Node root = load_scene_yaml(file);
  ClassNames names;
  if (root.IsNull()) {
    names.found = true;
    return names;
  }
  if (!root.IsMap()) throw InputError(where(file, root) + ": expected a map of instance id -> class name");

  // Keyed by scene: every top-level key is a name (not an id) whose value is a map.
  YAML::Node map = root;
  bool keyed = false;
  for (const auto& entry : root) {
    int id = 0;
    const std::string key = entry.first.Scalar();
    if (!parse_int(key, id) && key != "support") keyed = true;
  }
  if (keyed) {
    if (scene_name.empty() || !root[scene_name]) return names;  // found = false
    map = root[scene_name];
    if (!map.IsMap())
      throw InputError(where(file, map) + ": '" + scene_name + "' must map instance ids to class names");
  }
  names.found = true;
  for (const auto& entry : map) {
    const std::string key = entry.first.Scalar();
    int id = 0;
    if (key == "support") {
      if (!entry.second.IsScalar() || !parse_int(entry.second.Scalar(), id) || id <= 0) {
        throw InputError(where(file, entry.second) + ": 'support' must be a positive instance id");
      }
      names.support = id;
      continue;
    }
    if (!parse_int(key, id) || id <= 0 || id > 65535) {
      throw InputError(where(file, entry.first) + ": '" + key + "' is not an instance id (1..65535)");
    }
    if (!entry.second.IsScalar() || entry.second.Scalar().empty()) {
      throw InputError(where(file, entry.second) + ": the class of instance " + key +
                       " must be a non-empty name");
    }
    if (names.classes.count(id) != 0)
      throw InputError(where(file, entry.first) + ": instance " + key + " named twice");
    names.classes[id] = entry.second.Scalar();
    names.lines[id] = entry.first.Mark().line + 1;
  }
  return names;
}

void check_classes_present(const ClassNames& names, const InstanceImage& instances,
                           const std::filesystem::path& objects_file, const std::string& instances_what) {
  std::vector<char> seen(65536, 0);
  for (const std::uint16_t id : instances.data) seen[id] = 1;
  auto present = [&](int id) { return id >= 0 && id < 65536 && seen[static_cast<std::size_t>(id)] != 0; };
  for (const auto& [id, name] : names.classes) {
    if (!present(id)) {
      const auto line = names.lines.find(id);
      throw InputError(objects_file.string() +
                       (line != names.lines.end() ? ":" + std::to_string(line->second) : "") + ": instance " +
                       std::to_string(id) + " ('" + name + "') does not occur in " + instances_what);
    }
  }
  if (names.support != 0 && !present(names.support)) {
    throw InputError(objects_file.string() + ": the support instance " + std::to_string(names.support) +
                     " does not occur in " + instances_what);
  }
}

}  // namespace gopla::geometry::detail
