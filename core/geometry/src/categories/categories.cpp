// The category table: reading and checking data/categories.yaml.
#include <algorithm>
#include <cctype>

#include <yaml-cpp/yaml.h>

#include "gopla/geometry/categories.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/kernel/input_limits.hpp"
#include "gopla/kernel/install_paths.hpp"

namespace gopla::geometry {

namespace fs = std::filesystem;

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string at(const std::string& file, const YAML::Node& node) {
  const auto m = node.Mark();
  return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) + ": error: ";
}

Eigen::Vector3f size_of(const std::string& file, const YAML::Node& node, const std::string& what) {
  if (!node || !node.IsSequence() || node.size() != 3) {
    throw InputError(at(file, node) + what + " must be a list of three sizes in metres");
  }
  Eigen::Vector3f v;
  for (int i = 0; i < 3; ++i) {
    float x = 0;
    if (!YAML::convert<float>::decode(node[i], x) || !(x > 0) || x > 3) {
      throw InputError(at(file, node[i]) + what + " holds '" + node[i].Scalar() +
                       "', not a size in (0, 3] m");
    }
    v(i) = x;
  }
  return v;
}

}  // namespace

CategoryTable CategoryTable::load(const fs::path& path) {
  const std::string file = path.string();
  YAML::Node root;
  try {
    limits::check_file_size(limits::kYamlBytes, file);
    root = YAML::LoadFile(file);
  } catch (const YAML::BadFile&) {
    throw InputError(file + ": category table not found");
  } catch (const YAML::Exception& e) {
    throw InputError(file + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                     ": error: invalid YAML: " + e.msg);
  }
  if (!root.IsMap() || !root["gopla_categories"] || root["gopla_categories"].as<std::string>("") != "1") {
    throw InputError(file + ":1:1: error: expected 'gopla_categories: 1' at the top");
  }
  const YAML::Node list = root["categories"];
  if (!list || !list.IsMap() || list.size() == 0) {
    throw InputError(file + ":1:1: error: 'categories' must be a non-empty map of name -> category");
  }
  CategoryTable table;
  for (const auto& kv : list) {
    Category c;
    c.name = kv.first.Scalar();
    const YAML::Node& n = kv.second;
    if (!n.IsMap()) throw InputError(at(file, n) + "category '" + c.name + "' must be a map");
    for (const auto& field : n) {
      const std::string key = field.first.Scalar();
      if (key != "wordnet" && key != "size_min" && key != "size_max" && key != "anchor" &&
          key != "supports" && key != "aliases" && key != "printed") {
        throw InputError(at(file, field.first) + "unknown field '" + key + "' in category '" + c.name +
                         "' (expected wordnet, size_min, size_max, anchor, supports, aliases, printed)");
      }
    }
    if (!n["wordnet"] || !n["wordnet"].IsScalar()) {
      throw InputError(at(file, n) + "category '" + c.name + "' needs 'wordnet: lemma.n.NN'");
    }
    c.wordnet = n["wordnet"].Scalar();
    c.size_min = size_of(file, n["size_min"], "size_min");
    c.size_max = size_of(file, n["size_max"], "size_max");
    if ((c.size_min.array() > c.size_max.array()).any()) {
      throw InputError(at(file, n["size_min"]) + "size_min of '" + c.name + "' exceeds its size_max");
    }
    c.anchor = n["anchor"] ? n["anchor"].as<bool>() : true;
    c.supports = n["supports"] ? n["supports"].as<bool>() : false;
    if (n["printed"]) {
      c.printed = n["printed"].as<double>();
      if (!(c.printed >= 0 && c.printed <= 1))
        throw InputError(at(file, n["printed"]) + "printed of '" + c.name + "' must be a share from 0 to 1");
    }
    if (n["aliases"]) {
      for (const auto& a : n["aliases"]) c.aliases.push_back(lower(a.Scalar()));
    }
    if (table.categories_.count(c.name) != 0) {
      throw InputError(at(file, kv.first) + "category '" + c.name + "' is defined twice");
    }
    table.categories_[c.name] = std::move(c);
  }
  return table;
}

fs::path CategoryTable::default_file() {
  // The data folder beside the libraries (installed, or the build tree's links).
  const fs::path shared = install::data_file("data/categories.yaml");
  return shared.empty() ? fs::path("data/categories.yaml") : shared;
}

const Category* CategoryTable::find(const std::string& name) const {
  auto it = categories_.find(name);
  return it == categories_.end() ? nullptr : &it->second;
}

const Category* CategoryTable::resolve(const std::string& word) const {
  const std::string w = lower(word);
  if (const auto* c = find(w)) return c;
  for (const auto& [name, c] : categories_) {
    if (std::find(c.aliases.begin(), c.aliases.end(), w) != c.aliases.end()) return &c;
  }
  return nullptr;
}

std::vector<std::string> CategoryTable::names() const {
  std::vector<std::string> out;
  for (const auto& [name, c] : categories_) out.push_back(name);
  return out;
}

}  // namespace gopla::geometry
