// Example detector: reads the objects of a tabletop described in YAML.
//
//   - id: detect
//     kind: detector
//     plugin: tabletop_yaml
//
// Scene file (the request's `scene`):
//   support: { size: [1.2, 0.8] }           # metres, origin at the centre
//   objects:
//     - { id: 1, class: laptop, position: [0.0, 0.15], yaw: 0, size: [0.34, 0.24, 0.02] }
#include <yaml-cpp/yaml.h>

#include "example_plugins.hpp"
#include "gopla/kernel/param_binding.hpp"

namespace gopla::plugins::examples {

namespace {
std::string where(const std::string& file, const YAML::Node& node) {
  const auto m = node.Mark();
  return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) + ": error: ";
}

Eigen::VectorXd numbers(const std::string& file, const YAML::Node& node, int count, const char* what) {
  if (!node.IsSequence() || static_cast<int>(node.size()) != count) {
    throw InputError(where(file, node) + what + " must be a list of " + std::to_string(count) + " numbers");
  }
  Eigen::VectorXd v(count);
  for (int i = 0; i < count; ++i) {
    double x = 0;
    if (!YAML::convert<double>::decode(node[i], x) || !std::isfinite(x)) {
      throw InputError(where(file, node[i]) + what + " holds '" + node[i].Scalar() + "', not a number");
    }
    v(i) = x;
  }
  return v;
}

// Each parameter declared once: describe() shows it, the constructor reads it.
const ParamBindings<TabletopDetector::Options>& tabletop_params() {
  using O = TabletopDetector::Options;
  static const auto bindings = ParamBindings<O>().bind(
      &O::default_height, ParamSpec::real("default_height")
                              .def(0.1)
                              .range(0.001, 2.0)
                              .describe("height (m) of objects whose size gives only x and y"));
  return bindings;
}
}  // namespace

TabletopDetector::TabletopDetector(const StageConfig& config)
    : options_(tabletop_params().read(config.params)) {}

PluginDescriptor TabletopDetector::describe() {
  return tabletop_params().declare(
      describe_kind("tabletop_yaml", "1.0.0", "objects of a tabletop scene described in YAML (example)"));
}

Detections TabletopDetector::detect(const DetectorInputs& in, RunContext& /*ctx*/) {
  const std::string file = in.request.scene.string();
  if (file.empty()) throw InputError("the request names no scene");
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::BadFile&) {
    throw InputError(file + ": scene file not found");
  } catch (const YAML::Exception& e) {
    throw InputError(file + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                     ": error: invalid YAML: " + e.msg);
  }
  if (!root.IsMap() || !root["support"] || !root["objects"]) {
    throw InputError(file + ":1:1: error: a tabletop scene needs 'support' and 'objects'");
  }
  try {
    return read(file, root);
  } catch (const YAML::Exception& e) {
    throw InputError(file + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                     ": error: " + e.msg);
  }
}

Detections TabletopDetector::read(const std::string& file, const YAML::Node& root) const {
  Detections out;
  const Eigen::VectorXd support = numbers(file, root["support"]["size"], 2, "support.size");
  out.support_min = -support / 2;
  out.support_max = support / 2;
  for (const auto& node : root["objects"]) {
    Detection d;
    d.id = node["id"] ? node["id"].as<int>() : static_cast<int>(out.items.size()) + 1;
    for (const char* field : {"class", "position"}) {
      if (!node[field]) throw InputError(where(file, node) + "object without '" + field + "'");
    }
    d.class_name = node["class"].Scalar();
    const Eigen::VectorXd position = numbers(file, node["position"], 2, "position");
    const YAML::Node size_node = node["size"];
    Eigen::Vector3d size(0.1, 0.1, options_.default_height);
    if (size_node && size_node.size() == 3) {
      size = numbers(file, size_node, 3, "size");
    } else if (size_node) {
      size.head<2>() = numbers(file, size_node, 2, "size");
    }
    d.size = size;
    d.center = Eigen::Vector3d(position(0), position(1), size.z() / 2);
    d.yaw = node["yaw"] ? node["yaw"].as<double>() : 0.0;
    if (node["colour"]) d.colour = node["colour"].Scalar();
    if (out.find(d.id) != nullptr)
      throw InputError(where(file, node) + "duplicate object id " + std::to_string(d.id));
    out.items.push_back(d);
  }
  return out;
}

}  // namespace gopla::plugins::examples
