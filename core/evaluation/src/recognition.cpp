#include "gopla/evaluation/recognition.hpp"

#include <algorithm>

namespace gopla::evaluation {

RecognitionScore score_recognition(const SegmentationScore& segmentation,
                                   const std::map<int, std::string>& truth_classes,
                                   const Detections& detections) {
  RecognitionScore out;
  for (const ObjectMatch& m : segmentation.matches) {
    const auto truth = truth_classes.find(m.truth);
    if (truth == truth_classes.end() || truth->second.empty()) continue;
    RecognisedObject r;
    r.id = m.truth;
    r.truth = truth->second;
    const Detection* d = m.predicted != 0 && m.iou >= 0.5 ? detections.find(m.predicted) : nullptr;
    if (d != nullptr) {
      r.predicted = d->class_name;
      r.segment = d->id;
      r.guesses = d->guesses;
      r.top1 = d->class_name == r.truth;
      const std::size_t k = std::min<std::size_t>(3, d->guesses.size());
      r.top3 = r.top1 || std::any_of(d->guesses.begin(), d->guesses.begin() + static_cast<std::ptrdiff_t>(k),
                                     [&](const CategoryScore& g) { return g.category == r.truth; });
    }
    out.objects.push_back(std::move(r));
  }
  return out;
}

void RecognitionSummary::add(const RecognitionScore& score) {
  for (const RecognisedObject& r : score.objects) {
    ++objects;
    top1 += r.top1 ? 1 : 0;
    top3 += r.top3 ? 1 : 0;
    PerClass& c = per_class[r.truth];
    ++c.objects;
    c.top1 += r.top1 ? 1 : 0;
    c.top3 += r.top3 ? 1 : 0;
    ++confusion[r.truth][r.predicted];
  }
}

}  // namespace gopla::evaluation
