// Names for the segments of detector `euclidean_clusters`: the category
// recogniser of core/nn (gopla/nn/recogniser.hpp) on each segment's shape
// descriptor. Several checkpoints (an ensemble: the same recipe trained
// with other seeds) average their probabilities: one training seed moves
// the real frames' SR by several points, the average of several does not
// depend on one. In a build without libtorch, asking for it is an InputError.
#pragma once

#include <filesystem>
#include <memory>
#include <vector>

#include "gopla/types/detections.hpp"

namespace gopla::plugins::euclidean_clusters {

struct RecognitionOptions {
  std::filesystem::path checkpoint;  // resolved already
  // More checkpoints, resolved, of the same categories: their probabilities
  // are averaged with the first one's.
  std::vector<std::filesystem::path> ensemble;
  double min_score = 0.5;  // below: the segment stays "object" (with its guesses)
  int top_k = 3;           // guesses kept per segment
};

class SegmentRecogniser {
 public:
  // Loads the checkpoints once. InputError naming one when it is missing, not
  // a recogniser's, of another build's descriptor, or of other categories
  // than the first.
  explicit SegmentRecogniser(const RecognitionOptions& options);
  ~SegmentRecogniser();
  SegmentRecogniser(const SegmentRecogniser&) = delete;
  SegmentRecogniser& operator=(const SegmentRecogniser&) = delete;

  // Fills every detection's guesses and score from its points in
  // detections.scene; a detection whose class is not "object" (named by a
  // hint) keeps it, the others take the first guess when it clears
  // min_score.
  void name(Detections& detections) const;

 private:
  struct Model;
  RecognitionOptions options_;
  std::unique_ptr<Model> model_;
};

}  // namespace gopla::plugins::euclidean_clusters
