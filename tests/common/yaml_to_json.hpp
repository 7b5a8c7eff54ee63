// Test helper: YAML -> JSON with YAML 1.2 core scalars, so that YAML files can
// be checked against JSON Schemas with valijson's nlohmann-json adapter (its
// yaml-cpp adapter does not compile with uniqueItems in Debian 12's valijson).
#pragma once

#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>
#include <regex>
#include <string>

namespace gopla_testing {

inline nlohmann::json yaml_to_json(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: {
      auto j = nlohmann::json::object();
      for (const auto& kv : node) j[kv.first.Scalar()] = yaml_to_json(kv.second);
      return j;
    }
    case YAML::NodeType::Sequence: {
      auto j = nlohmann::json::array();
      for (const auto& item : node) j.push_back(yaml_to_json(item));
      return j;
    }
    case YAML::NodeType::Scalar: {
      const std::string& s = node.Scalar();
      if (node.Tag() == "!") return s;  // quoted: always a string
      if (s == "true" || s == "false") return s == "true";
      if (std::regex_match(s, std::regex("[-+]?[0-9]+"))) return std::stoll(s);
      if (std::regex_match(s, std::regex("[-+]?([0-9]*\\.[0-9]+|[0-9]+\\.?)([eE][-+]?[0-9]+)?"))) {
        return std::stod(s);
      }
      return s;
    }
    default:
      return nullptr;
  }
}

}  // namespace gopla_testing
