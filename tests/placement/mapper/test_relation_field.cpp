// The mapper relation_field alone, on rendered table tops detected by
// gt_instances: sizes of its maps, where each relation's map peaks, its errors.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "gopla/geometry/support.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/placement/affordance_maps.hpp"
#include "gopla/placement/object_source.hpp"
#include "gopla/types/resting_height.hpp"
#include "gopla/types/scene.hpp"
#include "stage_fixture.hpp"

namespace gopla::test {
namespace {

void expect_maps_in_unit_range(const AffordanceField& field) {
  for (const Eigen::VectorXd& m : field.per_plan) {
    EXPECT_GE(m.minCoeff(), 0.0);
    EXPECT_LE(m.maxCoeff(), 1.0);
  }
  EXPECT_GE(field.composed.minCoeff(), 0.0);
  EXPECT_LE(field.composed.maxCoeff(), 1.0);
  EXPECT_GE(field.coarse.minCoeff(), 0.0);
  EXPECT_LE(field.coarse.maxCoeff(), 1.0);
}

TEST(RelationField, SizesOnTheCrowdedDesk) {
  const TableScene& desk = crowded_desk();
  const Plans plans = make_plans(desk, {{3, Relation::Front}, {5, Relation::Left}});
  const AffordanceField field = run_mapper(desk, plans);
  ASSERT_EQ(field.per_plan.size(), 2u);
  EXPECT_EQ(field.size(), 2048);
  for (const Eigen::VectorXd& m : field.per_plan) EXPECT_EQ(m.size(), 2048);
  EXPECT_EQ(field.composed.size(), 2048);
  EXPECT_EQ(field.coarse.size(), 2048);
  EXPECT_EQ(field.centers.cols(), 2);  // top_k
  expect_maps_in_unit_range(field);
  // The points lie over the support, within the crop margin, from 2 cm under the plane to 0.6 m over it.
  const Detections& d = desk.detections;
  for (Eigen::Index i = 0; i < field.size(); ++i) {
    const Eigen::Vector3d p = field.points.col(i);
    ASSERT_TRUE((p.head<2>().array() >= d.support_min.array() - 0.05 - 1e-9).all()) << p.transpose();
    ASSERT_TRUE((p.head<2>().array() <= d.support_max.array() + 0.05 + 1e-9).all()) << p.transpose();
    ASSERT_GE(p.z(), -0.02 - 1e-9);
    ASSERT_LE(p.z(), 0.6 + 1e-9);
  }
  // The composition of the two plans' maps is the fine map; the coarse map comes from its high points.
  EXPECT_LT((field.composed - placement::compose_fine(field.per_plan)).cwiseAbs().maxCoeff(), 1e-12);
  // `points` is honoured.
  EXPECT_EQ(run_mapper(desk, plans, "{points: 300}").size(), 300);
}

TEST(RelationField, FewerPointsThanAskedForOnASmallCloud) {
  // A 40 x 30 pixel camera sees at most 1200 points.
  const auto tiny =
      render_table_scene("tiny-camera",
                         "support: { size: [1.2, 0.8] }\n"
                         "camera: { width: 40, height: 30, fx: 40 }\n"
                         "objects:\n"
                         "  - { id: 2, class: box, position: [0.0, 0.0], size: [0.3, 0.3, 0.15] }\n");
  ASSERT_NE(tiny->detections.find(2), nullptr);
  const Plans plans = make_plans(*tiny, {{2, Relation::Right}});
  const AffordanceField field = run_mapper(*tiny, plans);
  // Every finite point of the frame over the support's extent (5 cm margin, -2 cm to 0.6 m) is kept.
  const Scene& scene = *tiny->detections.scene;
  const Eigen::Matrix3Xd p = geometry::to_support_frame(scene.support, scene.cloud.xyz);
  const Detections& d = tiny->detections;
  Eigen::Index expected = 0;
  for (Eigen::Index i = 0; i < p.cols(); ++i) {
    if (!p.col(i).allFinite() || p(2, i) < -0.02 || p(2, i) > 0.6) continue;
    if ((p.col(i).head<2>().array() < d.support_min.array() - 0.05).any()) continue;
    if ((p.col(i).head<2>().array() > d.support_max.array() + 0.05).any()) continue;
    ++expected;
  }
  EXPECT_GT(expected, 100);
  EXPECT_LT(expected, 1200);
  EXPECT_EQ(field.size(), expected);
  ASSERT_EQ(field.per_plan.size(), 1u);
  EXPECT_EQ(field.per_plan[0].size(), expected);
  EXPECT_EQ(field.composed.size(), expected);
  EXPECT_EQ(field.coarse.size(), expected);
}

// One plan for each of the nine relations to the lone book: where each map peaks.
TEST(RelationField, EachRelationPeaksInItsSector) {
  const TableScene& scene = single_book();
  const Detection& book = scene.detection(2);
  std::vector<std::pair<int, Relation>> items;
  for (const Relation r : kAllRelations) items.emplace_back(2, r);
  const AffordanceField field = run_mapper(scene, make_plans(scene, items));
  ASSERT_EQ(field.per_plan.size(), kAllRelations.size());
  expect_maps_in_unit_range(field);
  for (std::size_t k = 0; k < kAllRelations.size(); ++k) {
    const Relation r = kAllRelations[k];
    SCOPED_TRACE(std::string(to_string(r)));
    Eigen::Index best = 0;
    EXPECT_GT(field.per_plan[k].maxCoeff(&best), 0.85);
    const Eigen::Vector3d p = field.points.col(best);
    if (r == Relation::On) {
      EXPECT_TRUE(footprint_contains(book, p.x(), p.y())) << p.transpose();
      EXPECT_NEAR(p.z(), book.center.z() + book.size.z() / 2, 0.015);
      continue;
    }
    const Eigen::Vector2d offset = p.head<2>() - book.center.head<2>();
    const double angle = std::atan2(offset.y(), offset.x());
    EXPECT_EQ(relation_for_angle(angle), r)
        << "peak at " << p.transpose() << ", " << angle * 180 / std::numbers::pi << " deg";
    EXPECT_LT(std::abs(std::remainder(angle - *relation_angle(r), 2 * std::numbers::pi)),
              12 * std::numbers::pi / 180);
    EXPECT_FALSE(footprint_contains(book, p.x(), p.y(), 0.04)) << "peak on or next to the book";
    EXPECT_LT(std::abs(p.z()), 0.01) << "planar relations peak on the table";
  }
}

TEST(RelationField, SinglePlanComposedAndCoarseAtTheTarget) {
  const TableScene& scene = single_book();
  const AffordanceField field = run_mapper(scene, make_plans(scene, {{2, Relation::Left}}), "{seed: 3}");
  ASSERT_EQ(field.per_plan.size(), 1u);
  EXPECT_EQ(field.composed, field.per_plan[0]);  // one map: the fine map is that map
  const Eigen::Vector3d mug = placement::object_model_for(scene.request)->size().cast<double>();
  const Eigen::Vector3d target = placement::relation_target(scene.detection(2), Relation::Left, mug);
  ASSERT_GE(field.centers.cols(), 1);
  for (Eigen::Index c = 0; c < field.centers.cols(); ++c) {
    EXPECT_LT((field.centers.col(c).head<2>() - target.head<2>()).norm(), 0.06)
        << field.centers.col(c).transpose();
  }
  Eigen::Index best = 0;
  field.coarse.maxCoeff(&best);
  EXPECT_LT((field.points.col(best).head<2>() - target.head<2>()).norm(), 0.06);
}

TEST(RelationField, UnknownAnchorIsInfeasible) {
  const TableScene& scene = single_book();
  Plans plans = make_plans(scene, {{2, Relation::Left}, {99, Relation::Front}});
  try {
    (void)run_mapper(scene, plans);
    FAIL() << "no error for anchor 99";
  } catch (const InfeasibleError& e) {
    EXPECT_EQ(e.reason(), "anchor_not_found");
    EXPECT_NE(std::string(e.what()).find("99"), std::string::npos) << e.what();
  }
}

TEST(RelationField, NoPlanOrNoSceneIsAnInputError) {
  const TableScene& scene = single_book();
  EXPECT_THROW((void)run_mapper(scene, Plans{}), InputError);
  Detections blind = scene.detections;
  blind.scene = nullptr;
  try {
    (void)run_mapper(scene.request, blind, make_plans(scene, {{2, Relation::Left}}));
    FAIL() << "no error without a scene";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("gt_instances"), std::string::npos) << what;
    EXPECT_NE(what.find("euclidean_clusters"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace gopla::test
