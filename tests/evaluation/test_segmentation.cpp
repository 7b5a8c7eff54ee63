// Segmentation scores (gopla/evaluation/segmentation.hpp): the Hungarian
// assignment against brute force, and the overlap measures on small frames
// whose answer is worked out by hand.
#include <algorithm>
#include <numeric>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "gopla/evaluation/segmentation.hpp"

namespace gopla::evaluation {
namespace {

double assigned_weight(const Eigen::MatrixXd& w, const std::vector<int>& a) {
  double sum = 0;
  for (std::size_t r = 0; r < a.size(); ++r)
    if (a[r] >= 0) sum += w(static_cast<Eigen::Index>(r), a[r]);
  return sum;
}

// The best total over every injective assignment of the smaller side.
double brute_force_best(const Eigen::MatrixXd& w) {
  const bool rows_first = w.rows() <= w.cols();
  const Eigen::MatrixXd m = rows_first ? w : Eigen::MatrixXd(w.transpose());
  std::vector<int> cols(static_cast<std::size_t>(m.cols()));
  std::iota(cols.begin(), cols.end(), 0);
  double best = -1e300;
  do {
    double sum = 0;
    for (Eigen::Index r = 0; r < m.rows(); ++r) sum += m(r, cols[static_cast<std::size_t>(r)]);
    best = std::max(best, sum);
  } while (std::next_permutation(cols.begin(), cols.end()));
  return best;
}

TEST(Assignment, MatchesBruteForceOnRandomMatrices) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> value(0, 1);
  for (int trial = 0; trial < 200; ++trial) {
    const int rows = 1 + trial % 6, cols = 1 + (trial / 6) % 6;
    Eigen::MatrixXd w(rows, cols);
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c) w(r, c) = value(rng) < 0.3 ? 0.0 : value(rng);
    const std::vector<int> a = max_weight_assignment(w);
    ASSERT_EQ(a.size(), static_cast<std::size_t>(rows));
    std::vector<int> used;
    for (const int c : a)
      if (c >= 0) used.push_back(c);
    std::sort(used.begin(), used.end());
    EXPECT_EQ(std::adjacent_find(used.begin(), used.end()), used.end()) << "a column used twice";
    EXPECT_EQ(used.size(), static_cast<std::size_t>(std::min(rows, cols)));
    EXPECT_NEAR(assigned_weight(w, a), brute_force_best(w), 1e-9)
        << rows << "x" << cols << " trial " << trial;
  }
}

TEST(Assignment, EmptySidesAssignNothing) {
  EXPECT_EQ(max_weight_assignment(Eigen::MatrixXd(3, 0)), std::vector<int>(3, -1));
  EXPECT_TRUE(max_weight_assignment(Eigen::MatrixXd(0, 2)).empty());
}

TEST(Segmentation, PerfectMasksScoreOne) {
  const std::vector<int> truth{0, 1, 1, 2, 2, 2, 0};
  const std::vector<int> predicted{0, 7, 7, 9, 9, 9, 0};  // other ids, same masks
  const SegmentationScore s = score_segmentation(truth, predicted);
  EXPECT_DOUBLE_EQ(s.precision, 1.0);
  EXPECT_DOUBLE_EQ(s.recall, 1.0);
  EXPECT_DOUBLE_EQ(s.f_measure, 1.0);
  EXPECT_EQ(s.objects, 2);
  EXPECT_EQ(s.predicted, 2);
  EXPECT_EQ(s.found, 2);
}

TEST(Segmentation, TwoTouchingObjectsMergedLoseTheSmallerOne) {
  // Objects of 6 and 2 points predicted as one segment of 8: it matches the
  // larger (overlap 6); P = 6/8, R = 6/8, the small one is not found.
  const std::vector<int> truth{1, 1, 1, 1, 1, 1, 2, 2, 0, 0};
  const std::vector<int> predicted{5, 5, 5, 5, 5, 5, 5, 5, 0, 0};
  const SegmentationScore s = score_segmentation(truth, predicted);
  EXPECT_DOUBLE_EQ(s.precision, 0.75);
  EXPECT_DOUBLE_EQ(s.recall, 0.75);
  EXPECT_DOUBLE_EQ(s.f_measure, 0.75);
  EXPECT_EQ(s.found, 1);  // IoU 6/8 for the large one, 2/8 for the small one
}

TEST(Segmentation, OverSegmentationAndSpillOntoTheTable) {
  // One object of 4 points split in two segments of 2, one of which also
  // takes 2 table points; precision counts every predicted point.
  const std::vector<int> truth{1, 1, 1, 1, 0, 0};
  const std::vector<int> predicted{3, 3, 4, 4, 4, 4};
  const SegmentationScore s = score_segmentation(truth, predicted);
  // Segment 3: overlap 2, F = 4/6; segment 4: overlap 2, F = 4/8: segment 3 is matched.
  EXPECT_DOUBLE_EQ(s.precision, 2.0 / 6.0);
  EXPECT_DOUBLE_EQ(s.recall, 2.0 / 4.0);
  EXPECT_NEAR(s.f_measure, 0.4, 1e-12);
  EXPECT_EQ(s.found, 1);  // segment 3: IoU 2/4 = 0.5
}

TEST(Segmentation, NothingPredictedHasZeroRecall) {
  const SegmentationScore s = score_segmentation({1, 1, 2}, {0, 0, 0});
  EXPECT_DOUBLE_EQ(s.recall, 0.0);
  EXPECT_DOUBLE_EQ(s.f_measure, 0.0);
  EXPECT_EQ(s.found, 0);
}

TEST(Segmentation, LengthsMustAgree) {
  EXPECT_THROW((void)score_segmentation({1, 2}, {1}), std::invalid_argument);
}

}  // namespace
}  // namespace gopla::evaluation
