// The PA checks of docs/benchmark.md on hand-made footprints: every relation
// exactly on, just inside and just outside its ±45° sector, the 0.20 m gap,
// and `on` at the anchor's edge.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "gopla/evaluation/metrics.hpp"
#include "gopla/geometry/footprint.hpp"

namespace gopla::evaluation {
namespace {

// A square footprint of side `side` centred at `c`, from z0 to z1.
geometry::Footprint square(Eigen::Vector2d c, double side, double z0 = 0, double z1 = 0.1) {
  Eigen::Matrix3Xd pts(3, 8);
  int k = 0;
  for (const double dx : {-0.5, 0.5})
    for (const double dy : {-0.5, 0.5})
      for (const double z : {z0, z1}) pts.col(k++) = Eigen::Vector3d(c.x() + dx * side, c.y() + dy * side, z);
  return geometry::footprint_of(pts);
}

Plan plan_of(Relation r) {
  Plan p;
  p.anchor_id = 2;
  p.relation = r;
  return p;
}

// The object's centre at `distance` from the anchor's, at `degrees` off the relation's direction.
geometry::Footprint at_angle(Relation r, double degrees_off, double distance = 0.15, double side = 0.04) {
  const double a = *relation_angle(r) + degrees_off * std::numbers::pi / 180;
  return square(Eigen::Vector2d(distance * std::cos(a), distance * std::sin(a)), side);
}

TEST(PlacementAccuracy, EveryRelationHoldsInsideAndOnItsSectorEdgeAndFailsJustOutside) {
  const geometry::Footprint anchor = square({0, 0}, 0.1);
  for (const Relation r : kAllRelations) {
    if (r == Relation::On) continue;
    SCOPED_TRACE(std::string(to_string(r)));
    EXPECT_TRUE(check_plan(anchor, at_angle(r, 0), plan_of(r)).holds);
    EXPECT_TRUE(check_plan(anchor, at_angle(r, 44.9), plan_of(r)).holds);
    EXPECT_TRUE(check_plan(anchor, at_angle(r, -44.9), plan_of(r)).holds);
    const PlanCheck edge = check_plan(anchor, at_angle(r, 45.0), plan_of(r));
    EXPECT_NEAR(edge.angle_error_deg, 45.0, 1e-6);
    EXPECT_TRUE(edge.holds) << edge.angle_error_deg;
    const PlanCheck outside = check_plan(anchor, at_angle(r, 45.1), plan_of(r));
    EXPECT_FALSE(outside.holds);
    EXPECT_EQ(outside.why, "direction");
    EXPECT_FALSE(check_plan(anchor, at_angle(r, -45.1), plan_of(r)).holds);
    EXPECT_FALSE(check_plan(anchor, at_angle(r, 180), plan_of(r)).holds);
  }
}

TEST(PlacementAccuracy, TheGapMayBeTwentyCentimetresAndNoMore) {
  const geometry::Footprint anchor = square({0, 0}, 0.1);
  // Right of the anchor: the anchor's edge at x = 0.05, the object's (side 0.04) at centre − 0.02.
  const geometry::Footprint at_limit = square({0.05 + 0.20 + 0.02, 0}, 0.04);
  const PlanCheck ok = check_plan(anchor, at_limit, plan_of(Relation::Right));
  EXPECT_NEAR(ok.gap, 0.20, 1e-9);
  EXPECT_TRUE(ok.holds);
  const PlanCheck far = check_plan(anchor, square({0.05 + 0.201 + 0.02, 0}, 0.04), plan_of(Relation::Right));
  EXPECT_FALSE(far.holds);
  EXPECT_EQ(far.why, "gap");
  // Touching counts as gap 0.
  EXPECT_NEAR(check_plan(anchor, square({0.07, 0}, 0.04), plan_of(Relation::Right)).gap, 0.0, 1e-9);
}

TEST(PlacementAccuracy, OnNeedsTheCentreOverTheAnchorAndTheBaseOnItsTop) {
  const geometry::Footprint anchor = square({0, 0}, 0.2, 0, 0.05);  // top at 5 cm
  EXPECT_TRUE(check_plan(anchor, square({0, 0}, 0.05, 0.05, 0.10), plan_of(Relation::On)).holds);
  // The centre exactly on the anchor's edge still counts; a millimetre past it does not.
  EXPECT_TRUE(check_plan(anchor, square({0.10, 0}, 0.05, 0.05, 0.10), plan_of(Relation::On)).holds);
  const PlanCheck past = check_plan(anchor, square({0.101, 0}, 0.05, 0.05, 0.10), plan_of(Relation::On));
  EXPECT_FALSE(past.holds);
  EXPECT_EQ(past.why, "not_over_anchor");
  // Over the anchor but standing on the table (base at 0, anchor top at 5 cm).
  const PlanCheck low = check_plan(anchor, square({0, 0}, 0.05, 0.0, 0.05), plan_of(Relation::On));
  EXPECT_FALSE(low.holds);
  EXPECT_EQ(low.why, "not_on_top");
  // Within the 2 cm tolerance of the top.
  EXPECT_TRUE(check_plan(anchor, square({0, 0}, 0.05, 0.065, 0.1), plan_of(Relation::On)).holds);
}

TEST(PlacementAccuracy, AnglesWrapAroundTheCircle) {
  EXPECT_NEAR(angle_between_deg(std::numbers::pi - 0.01, -std::numbers::pi + 0.01),
              0.02 * 180 / std::numbers::pi, 1e-9);
  EXPECT_NEAR(angle_between_deg(0, std::numbers::pi), 180, 1e-9);
}

TEST(PlacementAccuracy, InsideConvexIncludesTheBoundary) {
  const std::vector<Eigen::Vector2d> hull{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_TRUE(inside_convex(hull, {0.5, 0.5}));
  EXPECT_TRUE(inside_convex(hull, {1.0, 0.5}));
  EXPECT_TRUE(inside_convex(hull, {0.0, 0.0}));
  EXPECT_FALSE(inside_convex(hull, {1.001, 0.5}));
  EXPECT_FALSE(inside_convex({}, {0, 0}));
}

}  // namespace
}  // namespace gopla::evaluation
