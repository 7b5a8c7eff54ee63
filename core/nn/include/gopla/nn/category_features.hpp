// The category encoder of the learned stages. No CLIP weights exist offline,
// so a category is described by its WordNet Wu–Palmer similarity to each
// category of data/categories.yaml (the basis): similar categories get similar
// vectors, and an unseen category that WordNet knows lands near its kin.
#pragma once

#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace gopla::nn {

class CategoryFeatures {
 public:
  // The basis: the table's categories by name, each with its WordNet sense.
  explicit CategoryFeatures(std::vector<std::pair<std::string, std::string>> basis);

  // The basis of data/categories.yaml (built once per process).
  static const CategoryFeatures& standard();

  [[nodiscard]] int dim() const { return static_cast<int>(basis_.size()); }
  [[nodiscard]] const std::vector<std::pair<std::string, std::string>>& basis() const { return basis_; }

  // Similarity to every basis category. A name of the table (or an alias) uses
  // its sense; another word uses WordNet's first noun sense; a word WordNet does
  // not know gives all zeros. Cached per name; safe from several threads.
  [[nodiscard]] std::vector<float> of(const std::string& category) const;

 private:
  std::vector<std::pair<std::string, std::string>> basis_;
  mutable std::mutex mutex_;
  mutable std::map<std::string, std::vector<float>> cache_;
};

}  // namespace gopla::nn
