// What the instruction-conditioned mapper (the paper's V1 ablation: no
// translator, the raw instruction instead of plans) sees: the instruction as
// words, and each scene point with the category of the object it lies on.
// Computed the same way from a generated sample (training) and from
// detections (inference). Plain Eigen: no libtorch in this header.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gopla/nn/features.hpp"

namespace gopla::nn {

// The instruction's words: its runs of letters, lower-cased, the first
// `max_words` of them (a longer instruction is cut: the model reads no more).
[[nodiscard]] std::vector<std::string> instruction_words(const std::string& text, int max_words);

// A word's id among `vocabulary` hash buckets: 1 .. vocabulary-1 (FNV-1a);
// 0 is the padding of short instructions. No table: any word has an id.
[[nodiscard]] std::int64_t word_bucket(const std::string& word, int vocabulary);

// Per-point geometry of the instruction-conditioned mapper, one column per
// point: x, y relative to the scene frame's centre, the height above the
// plane, and 1 when the point lies in some object's footprint box (grown by
// 1 cm), else 0. The category features of that object follow in the network's
// input (object_of_points picks it).
inline constexpr int kScenePointFeatureCount = 4;
[[nodiscard]] Eigen::MatrixXf scene_point_features(const Eigen::Matrix3Xf& points,
                                                   const std::vector<int>& object_of_point);

// Per point, the index of the object of `objects` whose footprint box holds
// it (the smallest box when several do: a fruit on a plate is the fruit), or
// -1. `category` and `relation` of the objects are not used here.
[[nodiscard]] std::vector<int> object_of_points(const Eigen::Matrix3Xf& points,
                                                const std::vector<AnchorQuery>& objects);

}  // namespace gopla::nn
