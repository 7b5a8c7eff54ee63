#include "gopla/types/request.hpp"

#include <algorithm>
#include <set>

#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>

#include "gopla/kernel/input_limits.hpp"

namespace gopla {

namespace fs = std::filesystem;

Request read_request(const fs::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw InputError(name + ": request file not found");
  limits::check_file_size(limits::kYamlBytes, file);
  YAML::Node root;
  try {
    root = YAML::LoadFile(name);
  } catch (const YAML::Exception& e) {
    throw InputError(name + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                     ": error: invalid YAML: " + e.msg);
  }
  auto where = [&](const YAML::Node& n) {
    const auto m = n.Mark();
    return name + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
  };
  if (!root.IsMap())
    throw InputError(name + ":1:1: error: a request must be a map (instruction, scene, object)");
  static const std::set<std::string> fields{"instruction", "scene",     "object",
                                            "objects",     "reference", "options"};
  if (std::none_of(root.begin(), root.end(), [](const auto& kv) {
        return kv.first.IsScalar() && fields.count(kv.first.Scalar()) > 0;
      })) {
    // Not a request that went wrong but another kind of file: not quoted back.
    throw InputError(name + ":1:1: error: not a gopla request: none of its " + std::to_string(root.size()) +
                     " top-level fields is instruction, scene, object, objects, reference or options");
  }
  Request request;
  const fs::path base = file.parent_path();
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();
    const YAML::Node& v = kv.second;
    if (key == "options") {
      if (!v.IsMap()) throw InputError(where(v) + ": error: 'options' must be a map of strings");
      for (const auto& o : v) {
        if (!o.second.IsScalar()) {
          throw InputError(where(o.second) + ": error: option '" + o.first.Scalar() + "' must be a scalar");
        }
        request.options[o.first.Scalar()] = o.second.Scalar();
      }
      continue;
    }
    if (fields.count(key) == 0) {
      throw InputError(where(kv.first) + ": error: unknown field '" + limits::excerpt(key) +
                       "' (expected instruction, scene, object, objects, reference, options)");
    }
    if (!v.IsScalar()) throw InputError(where(v) + ": error: '" + key + "' must be a string");
    if (key == "instruction") request.instruction = v.Scalar();
    if (key == "scene" || key == "objects" || key == "reference") {
      fs::path p = v.Scalar();
      fs::path& field = key == "scene"     ? request.scene
                        : key == "objects" ? request.objects
                                           : request.reference;
      field = p.is_relative() ? (base / p).lexically_normal() : p;
    }
    if (key == "object") {
      // A mesh path is resolved like the scene; a bare category name stays as it is.
      fs::path p = v.Scalar();
      const bool looks_like_file = p.has_extension() || p.has_parent_path();
      request.object =
          looks_like_file && p.is_relative() ? (base / p).lexically_normal().string() : v.Scalar();
    }
  }
  return request;
}

void gopla_payload_to_json(const Request& request, nlohmann::json& out) {
  out = {{"instruction", request.instruction},
         {"scene", request.scene.string()},
         {"object", request.object},
         {"options", request.options}};
  if (!request.objects.empty()) out["objects"] = request.objects.string();
  if (!request.reference.empty()) out["reference"] = request.reference.string();
  if (request.frame) out["frame"] = "in memory";
}

}  // namespace gopla
