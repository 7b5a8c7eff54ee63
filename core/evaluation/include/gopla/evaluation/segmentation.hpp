// Class-agnostic instance segmentation scored against labelled masks, as the
// OSD / UOIS literature scores it (Xie et al., "Unseen Object Instance
// Segmentation for Robotic Environments", overlap measures): predicted and
// true objects matched one to one by the Hungarian method on their F-measure,
// then overlap precision, recall and F over all points; plus the share of
// true objects found at IoU >= 0.5. Definitions: docs/benchmark.md.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "gopla/types/scene.hpp"

namespace gopla::evaluation {

// The scene's objects per cloud point, as score_segmentation reads them: the
// instance id, 0 for the support's points and unlabelled ones; empty when the
// cloud has no instance ids.
[[nodiscard]] std::vector<int> object_ids(const Scene& scene);

// A true object and the prediction the Hungarian matching gave it.
struct ObjectMatch {
  int truth = 0;      // true object id
  int predicted = 0;  // predicted id, 0 when none
  double iou = 0;     // their intersection over union
};

struct SegmentationScore {
  double precision = 0;              // matched overlap / all predicted object points
  double recall = 0;                 // matched overlap / all true object points
  double f_measure = 0;              // 2PR / (P + R)
  int objects = 0;                   // true objects
  int predicted = 0;                 // predicted objects
  int found = 0;                     // true objects with a prediction at IoU >= 0.5
  std::vector<ObjectMatch> matches;  // one per true object, by id
};

// One frame: per point, the true object id and the predicted one (0 = not
// an object: background, support, invalid). Throws std::invalid_argument when
// the two differ in length.
[[nodiscard]] SegmentationScore score_segmentation(const std::vector<int>& truth,
                                                   const std::vector<int>& predicted);

// The assignment of rows to columns that maximises the summed weight (the
// Hungarian method, O(n^3)); result[r] = the column of row r, or -1 when there
// are more rows than columns and r is left over. Weights must be finite.
[[nodiscard]] std::vector<int> max_weight_assignment(const Eigen::MatrixXd& weight);

}  // namespace gopla::evaluation
