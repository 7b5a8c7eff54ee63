// Inputs of the instruction-conditioned mapper (instruction_features.hpp).
#include "gopla/nn/instruction_features.hpp"

#include <cctype>
#include <cmath>
#include <limits>

#include "gopla/kernel/error.hpp"

namespace gopla::nn {

std::vector<std::string> instruction_words(const std::string& text, int max_words) {
  std::vector<std::string> words;
  std::string word;
  auto flush = [&] {
    if (!word.empty() && static_cast<int>(words.size()) < max_words) words.push_back(word);
    word.clear();
  };
  for (const char c : text) {
    if (std::isalpha(static_cast<unsigned char>(c)) != 0)
      word.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
    else
      flush();
  }
  flush();
  return words;
}

std::int64_t word_bucket(const std::string& word, int vocabulary) {
  if (vocabulary < 2) throw InputError("word_bucket: the vocabulary needs at least 2 buckets");
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : word) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
  return 1 + static_cast<std::int64_t>(h % static_cast<std::uint64_t>(vocabulary - 1));
}

std::vector<int> object_of_points(const Eigen::Matrix3Xf& points, const std::vector<AnchorQuery>& objects) {
  std::vector<int> owner(static_cast<std::size_t>(points.cols()), -1);
  std::vector<float> owner_area(owner.size(), std::numeric_limits<float>::infinity());
  for (std::size_t k = 0; k < objects.size(); ++k) {
    const AnchorQuery& o = objects[k];
    const float area = (0.5F * o.size.x() + 0.01F) * (0.5F * o.size.y() + 0.01F);
    for (Eigen::Index i = 0; i < points.cols(); ++i) {
      const auto u = static_cast<std::size_t>(i);
      if (area < owner_area[u] && in_footprint_box(points.col(i), o)) {
        owner[u] = static_cast<int>(k);
        owner_area[u] = area;
      }
    }
  }
  return owner;
}

Eigen::MatrixXf scene_point_features(const Eigen::Matrix3Xf& points,
                                     const std::vector<int>& object_of_point) {
  if (object_of_point.size() != static_cast<std::size_t>(points.cols()))
    throw Error("scene_point_features: one object index per point expected");
  const SceneFrame frame = scene_frame(points);
  Eigen::MatrixXf f(kScenePointFeatureCount, points.cols());
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const Eigen::Vector3f p = points.col(i);
    f.col(i) << p.x() - frame.center.x(), p.y() - frame.center.y(), p.z(),
        object_of_point[static_cast<std::size_t>(i)] >= 0 ? 1.0F : 0.0F;
  }
  return f;
}

}  // namespace gopla::nn
