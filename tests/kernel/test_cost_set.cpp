// CostSet: weights, enabled=false, breakdowns, gradients, statistics, errors,
// and the resting heights it hands every term.
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gopla/stages/cost_set.hpp"
#include "gopla/types/resting_height.hpp"
#include "gopla_test/fixture_plugins.hpp"

namespace gopla_test {
namespace {

using gopla::CostBinding;
using gopla::CostSet;
using gopla::Params;
using gopla::PoseBatch;

std::shared_ptr<gopla::PluginObject> distance(double scale = 1.0, bool fail = false) {
  return std::make_shared<Distance>(
      gopla::StageConfig{"plan.distance", "distance", Params({{"scale", scale}, {"fail", fail}}), {}});
}

std::shared_ptr<gopla::PluginObject> yaw(double target = 0.0) {
  return std::make_shared<Yaw>(gopla::StageConfig{"plan.yaw", "yaw", Params({{"target", target}}), {}});
}

// Cost = the resting height CostSet hands it; counts the batches it saw.
class Height final : public gopla::CostTerm {
 public:
  void evaluate(const gopla::CostBatch& batch, gopla::CostOutput& out) override {
    out.cost = batch.resting_height.array();
    ++batches;
  }
  int batches = 0;
};

// Poses (x, y, yaw): (0, 0, 0), (1, 0, 0.5), (1, 2, -1).
PoseBatch three_poses() {
  PoseBatch batch;
  batch.poses.resize(3, 3);
  batch.poses << 0, 0, 0, 1, 0, 0.5, 1, 2, -1;
  return batch;
}

class CostSetTest : public testing::Test {
 protected:
  void prepare(CostSet& costs) {
    gopla::PlannerInputs in{request_, detections_, nullptr, nullptr};
    gopla::RunContext ctx("plan", gopla::CancellationToken{}, std::nullopt, nullptr);
    costs.prepare(in, ctx);
  }

  gopla::Request request_;
  gopla::Detections detections_;
};

TEST_F(CostSetTest, WeightedSum) {
  CostSet costs({{"distance", "distance", 2.0, true, distance()}, {"yaw", "yaw", 10.0, true, yaw()}});
  ASSERT_EQ(costs.size(), 2u);
  prepare(costs);
  Eigen::ArrayXd total;
  costs.evaluate(three_poses(), total);
  ASSERT_EQ(total.size(), 3);
  EXPECT_DOUBLE_EQ(total(0), 0.0);
  EXPECT_DOUBLE_EQ(total(1), 2.0 * 1 + 10.0 * 0.5);
  EXPECT_DOUBLE_EQ(total(2), 2.0 * 5 + 10.0 * 1);
}

TEST_F(CostSetTest, BreakdownIsWeightedPerTerm) {
  CostSet costs({{"distance", "distance", 2.0, true, distance()}, {"yaw", "yaw", 10.0, true, yaw()}});
  prepare(costs);
  Eigen::ArrayXd total;
  costs.evaluate(three_poses(), total);
  const auto breakdown = costs.breakdown(2);
  ASSERT_EQ(breakdown.size(), 2u);
  EXPECT_EQ(breakdown[0].first, "distance");
  EXPECT_DOUBLE_EQ(breakdown[0].second, 10.0);
  EXPECT_EQ(breakdown[1].first, "yaw");
  EXPECT_DOUBLE_EQ(breakdown[1].second, 10.0);
  EXPECT_TRUE(costs.breakdown(3).empty());  // past the batch
}

TEST_F(CostSetTest, DisabledTermCountsForNothing) {
  auto d = distance();
  CostSet costs({{"distance", "distance", 2.0, false, d}, {"yaw", "yaw", 1.0, true, yaw()}});
  prepare(costs);
  EXPECT_EQ(static_cast<Distance&>(*d).prepared, 0);  // disabled terms are not prepared
  Eigen::ArrayXd total;
  costs.evaluate(three_poses(), total);
  EXPECT_DOUBLE_EQ(total(2), 1.0);
  const auto breakdown = costs.breakdown(2);
  ASSERT_EQ(breakdown.size(), 1u);
  EXPECT_EQ(breakdown[0].first, "yaw");
  const auto stats = costs.stats();
  ASSERT_EQ(stats.size(), 2u);
  EXPECT_FALSE(stats[0].enabled);
  EXPECT_EQ(stats[0].evaluations, 0);
  EXPECT_EQ(stats[1].evaluations, 1);
}

TEST_F(CostSetTest, GradientIsWeighted) {
  CostSet costs({{"distance", "distance", 3.0, true, distance(0.5)}});
  prepare(costs);
  Eigen::ArrayXd total;
  Eigen::Array<double, Eigen::Dynamic, 3> gradient;
  costs.evaluate(three_poses(), total, &gradient);
  ASSERT_EQ(gradient.rows(), 3);
  // d/dx of 3 · 0.5 · (x² + y²) = 3x; d/dy = 3y.
  EXPECT_DOUBLE_EQ(gradient(2, 0), 3.0);
  EXPECT_DOUBLE_EQ(gradient(2, 1), 6.0);
  EXPECT_DOUBLE_EQ(gradient(2, 2), 0.0);
  EXPECT_DOUBLE_EQ(total(2), 7.5);
}

TEST_F(CostSetTest, StatisticsAcrossBatches) {
  auto d = distance();
  CostSet costs({{"near", "distance", 2.0, true, d}});
  prepare(costs);
  EXPECT_EQ(static_cast<Distance&>(*d).prepared, 1);
  Eigen::ArrayXd total;
  costs.evaluate(three_poses(), total);  // weighted 0, 2, 10
  PoseBatch one;
  one.poses.setZero(1, 3);
  one.poses(0, 0) = 3;  // weighted 18
  costs.evaluate(one, total);
  const auto stats = costs.stats();
  ASSERT_EQ(stats.size(), 1u);
  EXPECT_EQ(stats[0].id, "near");
  EXPECT_EQ(stats[0].plugin, "distance");
  EXPECT_DOUBLE_EQ(stats[0].weight, 2.0);
  EXPECT_EQ(stats[0].evaluations, 2);
  EXPECT_EQ(stats[0].poses, 4);
  EXPECT_DOUBLE_EQ(stats[0].min, 0.0);
  EXPECT_DOUBLE_EQ(stats[0].max, 18.0);
  EXPECT_DOUBLE_EQ(stats[0].mean, 30.0 / 4);
  EXPECT_GE(stats[0].milliseconds, 0.0);

  prepare(costs);  // a new planning call starts fresh statistics
  EXPECT_EQ(costs.stats()[0].evaluations, 0);
  EXPECT_EQ(costs.stats()[0].poses, 0);
}

TEST_F(CostSetTest, EmptySetAndEmptyBatch) {
  CostSet none({});
  EXPECT_TRUE(none.empty());
  Eigen::ArrayXd total;
  none.evaluate(three_poses(), total);
  EXPECT_EQ(total.size(), 3);
  EXPECT_DOUBLE_EQ(total.sum(), 0.0);

  CostSet costs({{"distance", "distance", 1.0, true, distance()}});
  prepare(costs);
  PoseBatch empty;
  costs.evaluate(empty, total);
  EXPECT_EQ(total.size(), 0);
  EXPECT_EQ(costs.stats()[0].poses, 0);
}

TEST_F(CostSetTest, EveryTermGetsTheRestingHeights) {
  // A 4 cm book at (1, 2) with an `on` plan: the third pose rests on its top.
  gopla::Detection book;
  book.id = 4;
  book.center = {1, 2, 0.02};
  book.size = {0.3, 0.3, 0.04};
  detections_.items.push_back(book);
  gopla::Plans plans;
  plans.items.push_back({4, "book", gopla::Relation::On});
  auto a = std::make_shared<Height>();
  auto b = std::make_shared<Height>();
  CostSet costs({{"a", "height", 1.0, true, a}, {"b", "height", 2.0, true, b}});
  const gopla::PlannerInputs in{request_, detections_, &plans, nullptr};
  gopla::RunContext ctx("plan", gopla::CancellationToken{}, std::nullopt, nullptr);
  costs.prepare(in, ctx);
  Eigen::ArrayXd total;
  const PoseBatch poses = three_poses();
  costs.evaluate(poses, total);
  EXPECT_EQ(a->batches, 1);
  EXPECT_EQ(b->batches, 1);
  EXPECT_DOUBLE_EQ(total(0), 0.0);
  EXPECT_DOUBLE_EQ(total(1), 0.0);
  EXPECT_DOUBLE_EQ(total(2), 3 * 0.04);
  // make_cost_batch, for a term called alone, gives the same heights.
  const gopla::CostBatch batch = gopla::make_cost_batch(poses, in);
  ASSERT_EQ(batch.size(), 3);
  EXPECT_EQ(batch.resting_height, gopla::resting_heights(poses, detections_, &plans));
  EXPECT_DOUBLE_EQ(batch.resting_height(2), 0.04);
}

TEST_F(CostSetTest, EvaluateBeforePrepareIsAnError) {
  CostSet costs({{"distance", "distance", 1.0, true, distance()}});
  Eigen::ArrayXd total;
  EXPECT_THROW(costs.evaluate(three_poses(), total), gopla::Error);
}

TEST_F(CostSetTest, TermFailureNamesTheTerm) {
  CostSet costs({{"broken", "distance", 1.0, true, distance(1.0, true)}});
  prepare(costs);
  Eigen::ArrayXd total;
  try {
    costs.evaluate(three_poses(), total);
    FAIL();
  } catch (const gopla::Error& e) {
    EXPECT_STREQ(e.what(), "cost 'broken' (distance): distance is broken");
  }
}

TEST_F(CostSetTest, RefusesObjectsThatAreNotCostTerms) {
  auto stage = std::make_shared<Refine>(gopla::StageConfig{"r", "refine", {}, {}});
  try {
    CostSet costs({{"odd", "refine", 1.0, true, stage}});
    FAIL();
  } catch (const gopla::Error& e) {
    EXPECT_STREQ(e.what(), "cost 'odd' (plugin refine) is not a gopla::CostTerm");
  }
}

}  // namespace
}  // namespace gopla_test
