// The category table (data/categories.yaml) and the functional similarity of
// two categories from WordNet, used by mutation in data generation and by
// translators to match synonyms.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace gopla::geometry {

struct Category {
  std::string name;     // "cereal box"
  std::string wordnet;  // "cereal_box.n.01"
  Eigen::Vector3f size_min = Eigen::Vector3f::Zero();
  Eigen::Vector3f size_max = Eigen::Vector3f::Zero();
  bool anchor = true;     // may anchor an instruction
  bool supports = false;  // objects may rest on top
  // Share of real products whose surface is printed (packaging graphics, a
  // label): the generator prints that share of its instances (surface_print.hpp).
  double printed = 0;
  std::vector<std::string> aliases;
};

class CategoryTable {
 public:
  // Reads and checks the table; InputError naming file, line and field.
  static CategoryTable load(const std::filesystem::path& file);
  // data/categories.yaml of this source tree or installation.
  static std::filesystem::path default_file();

  [[nodiscard]] const Category* find(const std::string& name) const;
  // The category a word or phrase names: its name or one of its aliases (case-insensitive).
  [[nodiscard]] const Category* resolve(const std::string& word) const;
  [[nodiscard]] std::vector<std::string> names() const;
  [[nodiscard]] std::size_t size() const { return categories_.size(); }

 private:
  std::map<std::string, Category> categories_;
};

// Wu–Palmer similarity in [0, 1] of two WordNet noun senses ("mug.n.04"),
// over ALL hypernym paths with the deepest common subsumer (not just the
// first hypernym: DESIGN §8). Throws InputError for an unknown sense.
[[nodiscard]] double wordnet_similarity(const std::string& sense_a, const std::string& sense_b);

// Functional similarity of two categories of the table (1 for the same one).
[[nodiscard]] double functional_similarity(const CategoryTable& table, const std::string& a,
                                           const std::string& b);

// Categories whose similarity to `name` is at least `threshold`, best first.
[[nodiscard]] std::vector<std::pair<std::string, double>> similar_categories(const CategoryTable& table,
                                                                             const std::string& name,
                                                                             double threshold);

}  // namespace gopla::geometry
