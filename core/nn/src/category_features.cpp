// WordNet features of categories (category_features.hpp).
#include "gopla/nn/category_features.hpp"

#include <algorithm>
#include <cctype>

#include "gopla/geometry/categories.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::nn {

CategoryFeatures::CategoryFeatures(std::vector<std::pair<std::string, std::string>> basis)
    : basis_(std::move(basis)) {}

const CategoryFeatures& CategoryFeatures::standard() {
  static const CategoryFeatures features = [] {
    const auto table = geometry::CategoryTable::load(geometry::CategoryTable::default_file());
    std::vector<std::pair<std::string, std::string>> basis;
    for (const std::string& name : table.names()) basis.emplace_back(name, table.find(name)->wordnet);
    return CategoryFeatures(std::move(basis));
  }();
  return features;
}

namespace {

// The WordNet sense a category word names: the table's, else the first noun sense.
std::string sense_of(const std::string& category) {
  static const auto table = geometry::CategoryTable::load(geometry::CategoryTable::default_file());
  if (const geometry::Category* known = table.resolve(category)) return known->wordnet;
  std::string lemma;
  for (const char c : category) lemma += c == ' ' ? '_' : static_cast<char>(std::tolower(c));
  return lemma + ".n.01";
}

}  // namespace

std::vector<float> CategoryFeatures::of(const std::string& category) const {
  const std::lock_guard lock(mutex_);
  if (const auto hit = cache_.find(category); hit != cache_.end()) return hit->second;
  std::vector<float> features(basis_.size(), 0.0F);
  const std::string sense = sense_of(category);
  try {
    for (std::size_t i = 0; i < basis_.size(); ++i)
      features[i] = static_cast<float>(geometry::wordnet_similarity(sense, basis_[i].second));
  } catch (const InputError&) {
    std::fill(features.begin(), features.end(), 0.0F);  // a word WordNet does not know
  }
  cache_.emplace(category, features);
  return features;
}

}  // namespace gopla::nn
