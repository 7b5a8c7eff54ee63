// Colour-naming scores (gopla/evaluation/colour_naming.hpp) on a frame worked
// out by hand, the annotation reader's refusals, and the shipped annotation
// of the real frames (data/bench/real_colours.yaml) read whole.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "gopla/evaluation/colour_naming.hpp"
#include "input_error.hpp"

namespace gopla::evaluation {
namespace {

namespace fs = std::filesystem;
using gopla_testing::input_error;

Detection coloured(int id, const std::string& colour) {
  Detection d;
  d.id = id;
  d.colour = colour;
  return d;
}

TEST(ColourNaming, MatchedPredictionsAreJudgedByMainAndAcceptedColours) {
  // Object 1 is segment 7, object 2 segment 8, object 3 segment 9, object 4
  // has none; object 5 is not annotated.
  const std::vector<int> truth{1, 1, 2, 2, 3, 3, 4, 4, 5, 5};
  const std::vector<int> predicted{7, 7, 8, 8, 9, 9, 0, 0, 6, 6};
  const SegmentationScore seg = score_segmentation(truth, predicted);
  Detections detections;
  detections.items = {coloured(7, "white"), coloured(8, "blue"), coloured(9, "green"), coloured(6, "red")};
  const ColourAnnotation annotation{{1, {"white"}}, {2, {"red", "blue"}}, {3, {"yellow"}}, {4, {"black"}}};
  const ColourScore score = score_colours(seg, annotation, detections);
  ASSERT_EQ(score.objects.size(), 4U);
  EXPECT_TRUE(score.objects[0].main);
  EXPECT_TRUE(score.objects[0].accepted);
  EXPECT_FALSE(score.objects[1].main);  // blue is accepted, red is the main colour
  EXPECT_TRUE(score.objects[1].accepted);
  EXPECT_FALSE(score.objects[2].accepted);
  EXPECT_EQ(score.objects[2].predicted, "green");
  EXPECT_FALSE(score.objects[3].found);

  ColourSummary sum;
  sum.add(score);
  EXPECT_EQ(sum.objects, 4U);
  EXPECT_EQ(sum.found, 3U);  // the missed object is counted apart, not as wrong
  EXPECT_EQ(sum.main, 1U);
  EXPECT_EQ(sum.accepted, 2U);
  EXPECT_EQ(sum.confusion.at("yellow").at("green"), 1U);
  EXPECT_EQ(sum.confusion.at("red").at("blue"), 1U);
}

TEST(ColourNaming, APartialOverlapIsNotFound) {
  // Segment 7 covers a third of object 1 and half of the background: IoU < 0.5.
  const std::vector<int> truth{1, 1, 1, 0, 0};
  const std::vector<int> predicted{7, 0, 0, 7, 0};
  const SegmentationScore seg = score_segmentation(truth, predicted);
  Detections detections;
  detections.items = {coloured(7, "white")};
  const ColourScore score = score_colours(seg, {{1, {"white"}}}, detections);
  ASSERT_EQ(score.objects.size(), 1U);
  EXPECT_FALSE(score.objects[0].found);
  EXPECT_FALSE(score.objects[0].main);
}

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = fs::path(testing::TempDir()) / name;
  std::ofstream(p) << text;
  return p;
}

TEST(ColourNaming, TheReaderNamesFileLineAndWhatWasExpected) {
  const std::string head = "gopla_colour_annotations: 1\nframes:\n";
  const fs::path teal = write("teal.yaml", head + "  test44: {2: [white]}\n  test45: {3: [teal]}\n");
  EXPECT_NE(input_error([&] { (void)read_colour_annotations(teal); }).find("teal.yaml:4:"),
            std::string::npos);
  EXPECT_NE(input_error([&] { (void)read_colour_annotations(teal); }).find("'teal' is not a palette colour"),
            std::string::npos);
  const fs::path empty = write("empty.yaml", head + "  test44: {2: []}\n");
  EXPECT_NE(input_error([&] { (void)read_colour_annotations(empty); }).find("non-empty list"),
            std::string::npos);
  const fs::path id = write("id.yaml", head + "  test44: {two: [white]}\n");
  EXPECT_NE(input_error([&] { (void)read_colour_annotations(id); }).find("an instance id is an integer"),
            std::string::npos);
  const fs::path version = write("version.yaml", "gopla_colour_annotations: 2\nframes: {}\n");
  EXPECT_NE(input_error([&] { (void)read_colour_annotations(version); }).find("this build reads 1"),
            std::string::npos);
  const fs::path none = write("none.yaml", "colours: {}\n");
  EXPECT_NE(
      input_error([&] { (void)read_colour_annotations(none); }).find("needs 'gopla_colour_annotations: 1'"),
      std::string::npos);
  EXPECT_NE(input_error([&] {
              (void)read_colour_annotations(fs::path(testing::TempDir()) / "missing.yaml");
            }).find("cannot read"),
            std::string::npos);
}

TEST(ColourNaming, TheRealFramesAnnotationIsWhole) {
  // 19 frames, 194 objects: every instance of objects.yaml (data/bench/real_colours.yaml).
  const auto frames =
      read_colour_annotations(fs::path(GOPLA_SOURCE_DIR) / "data" / "bench" / "real_colours.yaml");
  EXPECT_EQ(frames.size(), 19U);
  std::size_t objects = 0;
  for (const auto& [frame, annotation] : frames) objects += annotation.size();
  EXPECT_EQ(objects, 194U);
}

}  // namespace
}  // namespace gopla::evaluation
