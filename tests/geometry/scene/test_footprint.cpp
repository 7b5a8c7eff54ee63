// Footprints: convex hulls, centroids, gaps, and relations at the sector boundaries.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "gopla/geometry/footprint.hpp"
#include "gopla/kernel/error.hpp"

namespace {

using Eigen::Vector2d;
using gopla::Relation;
using gopla::geometry::Footprint;
using gopla::geometry::footprint_of;
using gopla::geometry::relation_between;

constexpr double kDeg = std::numbers::pi / 180;

// An axis-aligned square of side `side` centred at (cx, cy), z from z0 to z1,
// as a grid of points (interior points too, so that the hull has work to do).
Footprint square(double cx, double cy, double side, double z0 = 0, double z1 = 0.1) {
  Eigen::Matrix3Xd p(3, 11 * 11 * 2);
  int k = 0;
  for (int i = 0; i <= 10; ++i) {
    for (int j = 0; j <= 10; ++j) {
      for (double z : {z0, z1}) p.col(k++) << cx + side * (i / 10.0 - 0.5), cy + side * (j / 10.0 - 0.5), z;
    }
  }
  return footprint_of(p);
}

TEST(Footprint, HullCentroidAreaOfASquare) {
  const Footprint f = square(0.3, -0.2, 0.1, 0.0, 0.12);
  ASSERT_EQ(f.hull.size(), 4U) << "collinear edge points are not hull vertices";
  EXPECT_NEAR(f.area, 0.01, 1e-12);
  EXPECT_NEAR(f.center.x(), 0.3, 1e-12);
  EXPECT_NEAR(f.center.y(), -0.2, 1e-12);
  EXPECT_NEAR(f.extent().x(), 0.1, 1e-12);
  EXPECT_NEAR(f.extent().y(), 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(f.min_z, 0.0);
  EXPECT_DOUBLE_EQ(f.max_z, 0.12);
  // Counter-clockwise: every turn is to the left.
  for (std::size_t i = 0; i < f.hull.size(); ++i) {
    const Vector2d a = f.hull[i], b = f.hull[(i + 1) % 4], c = f.hull[(i + 2) % 4];
    const Vector2d e = b - a, g = c - b;
    EXPECT_GT(e.x() * g.y() - e.y() * g.x(), 0);
  }
}

TEST(Footprint, HullOfRandomPointsHoldsEveryPointAndIsConvex) {
  std::mt19937 rng(17);
  std::normal_distribution<double> g(0, 1);
  for (int n : {5, 70, 3000}) {
    std::vector<Vector2d> points(static_cast<std::size_t>(n));
    for (auto& p : points) p = Vector2d(g(rng), 0.3 * g(rng));
    const auto hull = gopla::geometry::convex_hull(points);
    ASSERT_GE(hull.size(), 3U);
    for (std::size_t i = 0; i < hull.size(); ++i) {
      const Vector2d a = hull[i], b = hull[(i + 1) % hull.size()];
      EXPECT_NE(std::find(points.begin(), points.end(), a), points.end()) << "a vertex is an input point";
      for (const auto& p : points) {
        const Vector2d e = b - a, q = p - a;
        EXPECT_GE(e.x() * q.y() - e.y() * q.x(), -1e-12) << "every point on the inner side of every edge";
      }
    }
  }
}

TEST(Footprint, CentroidOfATriangleIsTheAreaCentroidNotTheVertexMean) {
  // Many points near one corner must not pull the centre.
  Eigen::Matrix3Xd p(3, 103);
  p.col(0) << 0, 0, 0;
  p.col(1) << 3, 0, 0;
  p.col(2) << 0, 3, 0;
  for (int i = 0; i < 100; ++i) p.col(3 + i) << 0.01 * (i % 10), 0.01 * (i / 10), 0;
  const Footprint f = footprint_of(p);
  EXPECT_EQ(f.hull.size(), 3U);
  EXPECT_NEAR(f.area, 4.5, 1e-12);
  EXPECT_NEAR(f.center.x(), 1.0, 1e-12);
  EXPECT_NEAR(f.center.y(), 1.0, 1e-12);
}

TEST(Footprint, DegenerateInputs) {
  Eigen::Matrix3Xd one(3, 3);
  one << 1, 1, 1, 2, 2, 2, 0, 0.1, 0.2;  // the same (x, y) three times
  const Footprint point = footprint_of(one);
  EXPECT_EQ(point.hull.size(), 1U);
  EXPECT_EQ(point.area, 0);
  EXPECT_EQ(point.center, Vector2d(1, 2));
  Eigen::Matrix3Xd line(3, 3);
  line << 0, 1, 2, 0, 1, 2, 0, 0, 0;
  const Footprint segment = footprint_of(line);
  EXPECT_EQ(segment.hull.size(), 2U);
  EXPECT_NEAR(segment.center.x(), 1, 1e-12);
  EXPECT_THROW((void)footprint_of(Eigen::Matrix3Xd(3, 0)), gopla::InputError);
}

TEST(Relation, SectorsAtTheirBoundaries) {
  const Footprint anchor = square(0, 0, 0.1);
  // Every direction ±(22.5° - ε) stays in its sector; just past the boundary is the neighbour.
  const std::pair<double, Relation> directions[] = {{0, Relation::Right},   {45, Relation::RightBehind},
                                                    {90, Relation::Behind}, {135, Relation::LeftBehind},
                                                    {180, Relation::Left},  {-135, Relation::LeftFront},
                                                    {-90, Relation::Front}, {-45, Relation::RightFront}};
  for (std::size_t i = 0; i < 8; ++i) {
    const auto [deg, rel] = directions[i];
    const Relation ccw_neighbour = directions[(i + 1) % 8].second;
    const Relation cw_neighbour = directions[(i + 7) % 8].second;
    for (double offset : {0.0, 22.4, -22.4, 22.6, -22.6}) {
      const double a = (deg + offset) * kDeg;
      const Footprint object = square(0.5 * std::cos(a), 0.5 * std::sin(a), 0.1);
      const auto m = relation_between(anchor, object);
      const Relation expected = offset > 22.5 ? ccw_neighbour : offset < -22.5 ? cw_neighbour : rel;
      EXPECT_EQ(m.sector, expected) << deg << "° + " << offset << "°";
      EXPECT_EQ(m.relation, expected);
      EXPECT_FALSE(m.overlapping);
      EXPECT_NEAR(std::remainder(m.angle - a, 2 * std::numbers::pi), 0, 1e-9);
    }
  }
}

TEST(Relation, OnTopIsSeparateFromTheSectors) {
  const Footprint anchor = square(0, 0, 0.4, 0.0, 0.05);        // a book
  const Footprint mug = square(0.05, 0.02, 0.08, 0.05, 0.15);   // resting on it
  const Footprint beside = square(0.10, 0.0, 0.08, 0.0, 0.10);  // overlapping in plan, on the table
  const auto on = relation_between(anchor, mug);
  EXPECT_TRUE(on.overlapping);
  EXPECT_EQ(on.gap, 0);
  EXPECT_EQ(on.relation, Relation::On);
  EXPECT_EQ(on.sector, Relation::Right) << "the sector is still reported";
  const auto next = relation_between(anchor, beside);
  EXPECT_TRUE(next.overlapping);
  EXPECT_EQ(next.relation, Relation::Right) << "overlapping but not on top";
}

TEST(Relation, GapsOfSeparatedTouchingAndOverlappingSquares) {
  const Footprint a = square(0, 0, 0.2);
  // Side by side, 0.3 m apart between facing edges.
  auto m = relation_between(a, square(0.5, 0, 0.2));
  EXPECT_NEAR(m.gap, 0.3, 1e-12);
  EXPECT_FALSE(m.overlapping);
  // Diagonal: corner to corner.
  m = relation_between(a, square(0.5, 0.5, 0.2));
  EXPECT_NEAR(m.gap, std::hypot(0.3, 0.3), 1e-12);
  EXPECT_EQ(m.sector, Relation::RightBehind);
  // Touching edges, overlapping, and one inside the other.
  m = relation_between(a, square(0.2, 0, 0.2));
  EXPECT_NEAR(m.gap, 0, 1e-12);
  m = relation_between(a, square(0.15, 0.05, 0.2));
  EXPECT_EQ(m.gap, 0);
  EXPECT_TRUE(m.overlapping);
  m = relation_between(a, square(0.01, 0.01, 0.05));
  EXPECT_EQ(m.gap, 0);
  EXPECT_TRUE(m.overlapping);
  m = relation_between(square(0.01, 0.01, 0.05), a);
  EXPECT_TRUE(m.overlapping) << "containment either way";
  // Symmetric, and for rotated squares (diamonds) the gap is along the diagonal.
  const std::vector<Vector2d> diamond{{1, 0}, {2, 1}, {1, 2}, {0, 1}};
  const std::vector<Vector2d> unit{{-1, -1}, {-0.5, -1}, {-0.5, -0.5}, {-1, -0.5}};
  // The diamond's edge x + y = 1 is sqrt(2) from the square's corner (-0.5, -0.5).
  EXPECT_NEAR(gopla::geometry::polygon_distance(unit, diamond), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(gopla::geometry::polygon_distance(diamond, unit), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(gopla::geometry::polygon_distance({{3, 1}}, diamond), 1.0, 1e-12) << "a point";
}

}  // namespace
