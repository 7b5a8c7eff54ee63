// Colour names scored against a person's annotation of a real frame
// (data/bench/real_colours.yaml): each annotated object, through the
// prediction the segmentation's Hungarian matching gave it
// (segmentation.hpp), is named right when that prediction overlaps it at
// IoU >= 0.5 and the detection's colour is the annotation's main colour
// ("main"), or any colour the annotator accepts ("accepted"). Objects the
// segmentation missed are counted apart, not as wrong: this scores the
// naming, recognition.hpp already charges the misses. Definitions:
// docs/benchmark.md.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "gopla/evaluation/segmentation.hpp"
#include "gopla/types/detections.hpp"

namespace gopla::evaluation {

// One frame's annotation: instance id -> the colour names a person accepts,
// main colour first (palette names of gopla/geometry/colour_names.hpp).
using ColourAnnotation = std::map<int, std::vector<std::string>>;

// The annotation file: frame name ("test44") -> its annotation. Throws
// InputError naming the file and line for a malformed file, a colour outside
// the palette or an empty list.
[[nodiscard]] std::map<std::string, ColourAnnotation> read_colour_annotations(
    const std::filesystem::path& file);

struct NamedColour {
  int id = 0;
  std::vector<std::string> truth;  // accepted names, main first
  std::string predicted;           // the detection's colour; "" when it has none
  bool found = false;              // a prediction at IoU >= 0.5
  bool main = false, accepted = false;
};

struct ColourScore {
  std::vector<NamedColour> objects;  // the annotated objects of the frame, by id
};

[[nodiscard]] ColourScore score_colours(const SegmentationScore& segmentation,
                                        const ColourAnnotation& annotation, const Detections& detections);

// Over frames: the found objects, how many are named right, and the
// confusion of the main colour with the predicted one.
struct ColourSummary {
  std::size_t objects = 0, found = 0, main = 0, accepted = 0;
  std::map<std::string, std::map<std::string, std::size_t>> confusion;  // main -> predicted -> count
  void add(const ColourScore& score);
  [[nodiscard]] static double percent(std::size_t part, std::size_t whole) {
    return whole == 0 ? 0.0 : 100.0 * static_cast<double>(part) / static_cast<double>(whole);
  }
};

}  // namespace gopla::evaluation
