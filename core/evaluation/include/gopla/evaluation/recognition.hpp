// Naming scored against a real frame's class names: each labelled object,
// through the prediction the segmentation's Hungarian matching gave it
// (segmentation.hpp), is recognised when that prediction overlaps it at
// IoU >= 0.5 and its class (top-1) or one of its three best guesses (top-3)
// is the true one. An object the segmentation missed counts as wrong on both.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "gopla/evaluation/segmentation.hpp"
#include "gopla/types/detections.hpp"

namespace gopla::evaluation {

struct RecognisedObject {
  int id = 0;
  std::string truth;      // the labelled class
  std::string predicted;  // the detection's class ("object" when unnamed); "" when not found
  bool top1 = false, top3 = false;
  int segment = 0;                     // the matched detection's id; 0 when not found
  std::vector<CategoryScore> guesses;  // its recogniser's guesses, best first
  // The recogniser's input for that segment (geometry/object_descriptor.hpp),
  // filled only when the bench is asked for it (RunBenchOptions::descriptors).
  std::vector<float> descriptor;
};

struct RecognitionScore {
  std::vector<RecognisedObject> objects;  // the labelled objects that have a class
};

[[nodiscard]] RecognitionScore score_recognition(const SegmentationScore& segmentation,
                                                 const std::map<int, std::string>& truth_classes,
                                                 const Detections& detections);

// Over frames: counts per true class, and the confusion of true classes with
// predicted ones ("" = not found).
struct RecognitionSummary {
  std::size_t objects = 0, top1 = 0, top3 = 0;
  struct PerClass {
    std::size_t objects = 0, top1 = 0, top3 = 0;
  };
  std::map<std::string, PerClass> per_class;
  std::map<std::string, std::map<std::string, std::size_t>> confusion;
  void add(const RecognitionScore& score);
  [[nodiscard]] static double percent(std::size_t part, std::size_t whole) {
    return whole == 0 ? 0.0 : 100.0 * static_cast<double>(part) / static_cast<double>(whole);
  }
};

}  // namespace gopla::evaluation
