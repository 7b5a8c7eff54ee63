// Recognition scores (gopla/evaluation/recognition.hpp) on frames worked out
// by hand: the matched prediction's class and guesses against the true class,
// a missed object wrong on both counts, the summary's per-class counts.
#include <gtest/gtest.h>

#include "gopla/evaluation/recognition.hpp"

namespace gopla::evaluation {
namespace {

Detection detection(int id, const std::string& name, std::vector<CategoryScore> guesses = {}) {
  Detection d;
  d.id = id;
  d.class_name = name;
  d.guesses = std::move(guesses);
  return d;
}

TEST(Recognition, MatchedPredictionsAreJudgedByClassAndGuesses) {
  // Object 1 (bowl) is segment 7 exactly; object 2 (box) is segment 8 exactly;
  // object 3 (mug) has no segment.
  const std::vector<int> truth{1, 1, 1, 2, 2, 2, 3, 3, 0};
  const std::vector<int> predicted{7, 7, 7, 8, 8, 8, 0, 0, 0};
  const SegmentationScore seg = score_segmentation(truth, predicted);
  ASSERT_EQ(seg.matches.size(), 3U);
  EXPECT_EQ(seg.matches[0].predicted, 7);
  EXPECT_DOUBLE_EQ(seg.matches[0].iou, 1.0);
  EXPECT_EQ(seg.matches[2].predicted, 0);

  Detections detections;
  detections.items.push_back(detection(7, "bowl", {{"bowl", 0.9}, {"plate", 0.05}, {"tin", 0.02}}));
  detections.items.push_back(detection(8, "object", {{"book", 0.4}, {"box", 0.35}, {"tin", 0.1}}));
  const RecognitionScore r = score_recognition(seg, {{1, "bowl"}, {2, "box"}, {3, "mug"}}, detections);
  ASSERT_EQ(r.objects.size(), 3U);
  EXPECT_TRUE(r.objects[0].top1);
  EXPECT_TRUE(r.objects[0].top3);
  EXPECT_FALSE(r.objects[1].top1);  // unnamed ("object"), but its second guess is right
  EXPECT_TRUE(r.objects[1].top3);
  EXPECT_EQ(r.objects[1].predicted, "object");
  EXPECT_FALSE(r.objects[2].top1);  // missed by the segmentation
  EXPECT_FALSE(r.objects[2].top3);
  EXPECT_EQ(r.objects[2].predicted, "");

  RecognitionSummary sum;
  sum.add(r);
  EXPECT_EQ(sum.objects, 3U);
  EXPECT_EQ(sum.top1, 1U);
  EXPECT_EQ(sum.top3, 2U);
  EXPECT_EQ(sum.per_class.at("box").top3, 1U);
  EXPECT_EQ(sum.confusion.at("box").at("object"), 1U);
  EXPECT_EQ(sum.confusion.at("mug").at(""), 1U);
}

TEST(Recognition, APartialOverlapBelowHalfIsNotFound) {
  // Object 1 (4 points) matched to a segment that also covers 5 table points: IoU 4/9.
  const std::vector<int> truth{1, 1, 1, 1, 0, 0, 0, 0, 0};
  const std::vector<int> predicted{5, 5, 5, 5, 5, 5, 5, 5, 5};
  const SegmentationScore seg = score_segmentation(truth, predicted);
  Detections detections;
  detections.items.push_back(detection(5, "can"));
  const RecognitionScore r = score_recognition(seg, {{1, "can"}}, detections);
  ASSERT_EQ(r.objects.size(), 1U);
  EXPECT_FALSE(r.objects[0].top1);
  EXPECT_EQ(r.objects[0].predicted, "");
}

TEST(Recognition, ObjectsWithoutAClassAreNotCounted) {
  const SegmentationScore seg = score_segmentation({1, 2}, {1, 2});
  Detections detections;
  detections.items.push_back(detection(1, "mug"));
  detections.items.push_back(detection(2, "mug"));
  EXPECT_EQ(score_recognition(seg, {{1, "mug"}}, detections).objects.size(), 1U);
}

}  // namespace
}  // namespace gopla::evaluation
