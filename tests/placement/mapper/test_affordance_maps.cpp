// core/placement's affordance maps called directly: the label shape of
// DESIGN §7, the support function of a footprint, the target of each
// relation, the fine and the coarse composition.
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "gopla/kernel/error.hpp"
#include "gopla/placement/affordance_maps.hpp"
#include "gopla/types/relation.hpp"

namespace gopla::test {
namespace {

using placement::affordance_label;
using placement::compose_coarse;
using placement::compose_fine;
using placement::half_extent_along;
using placement::relation_target;

Detection box(Eigen::Vector2d center, Eigen::Vector3d size, double yaw) {
  Detection d;
  d.id = 2;
  d.class_name = "box";
  d.center = Eigen::Vector3d(center.x(), center.y(), size.z() / 2);
  d.size = size;
  d.yaw = yaw;
  return d;
}

TEST(AffordanceLabel, OneAtTheTargetZeroFarAway) {
  EXPECT_DOUBLE_EQ(affordance_label(0.0), 1.0);
  EXPECT_DOUBLE_EQ(affordance_label(-0.01), 1.0);  // a distance is never negative: clamped
  EXPECT_DOUBLE_EQ(affordance_label(0.3), 0.0);
  EXPECT_DOUBLE_EQ(affordance_label(5.0), 0.0);
  // d^0.95 (mm) reaches R = 200 at d = 200^(1/0.95) mm = 264.3 mm: zero from there on, not from R itself.
  const double zero_at = std::pow(200.0, 1.0 / 0.95) / 1000.0;
  EXPECT_NEAR(zero_at, 0.2643, 1e-4);
  EXPECT_DOUBLE_EQ(affordance_label(zero_at * (1 + 1e-9)), 0.0);
  EXPECT_GT(affordance_label(zero_at * 0.99), 0.0);
  EXPECT_NEAR(affordance_label(0.2), 1.0 - std::pow(200.0, 0.95) / 200.0, 1e-12);  // 0.232 at R
  // With exponent 1 the label is the plain cone: 0 exactly at R.
  EXPECT_NEAR(affordance_label(0.1, 0.2, 1.0), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(affordance_label(0.2, 0.2, 1.0), 0.0);
}

TEST(AffordanceLabel, ShapeInMillimetresAndMonotone) {
  double previous = 2.0;
  for (double d = 0.0; d <= 0.4; d += 0.0005) {
    const double label = affordance_label(d);
    const double expected = 1.0 - std::min(std::pow(d * 1000.0, 0.95), 200.0) / 200.0;
    ASSERT_NEAR(label, expected, 1e-12) << "d = " << d;
    ASSERT_GE(label, 0.0);
    ASSERT_LE(label, 1.0);
    ASSERT_LE(label, previous) << "not monotone at d = " << d;
    if (d < 0.26) {
      ASSERT_LT(label, previous) << "flat before the zero at d = " << d;
    }
    previous = label;
  }
  // The radius scales the shape: R = 0.1 m reaches zero at 100^(1/0.95) mm.
  EXPECT_DOUBLE_EQ(affordance_label(std::pow(100.0, 1.0 / 0.95) / 1000.0 * 1.0001, 0.1), 0.0);
  EXPECT_NEAR(affordance_label(0.05, 0.1), 1.0 - std::pow(50.0, 0.95) / 100.0, 1e-12);
}

TEST(HalfExtentAlong, IsTheFootprintsSupportFunction) {
  const Detection axis = box({0, 0}, {0.4, 0.2, 0.1}, 0.0);
  EXPECT_NEAR(placement::half_extent_along(axis, {1, 0}), 0.2, 1e-12);
  EXPECT_NEAR(placement::half_extent_along(axis, {0, -1}), 0.1, 1e-12);
  EXPECT_NEAR(placement::half_extent_along(axis, Eigen::Vector2d(1, 1).normalized()), 0.3 / std::sqrt(2.0),
              1e-12);
  const Detection turned = box({0.3, -0.1}, {0.4, 0.2, 0.1}, std::numbers::pi / 2);
  EXPECT_NEAR(placement::half_extent_along(turned, {1, 0}), 0.1, 1e-12);
  EXPECT_NEAR(placement::half_extent_along(turned, {0, 1}), 0.2, 1e-12);
  // Against the corners, for random footprints and directions.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-std::numbers::pi, std::numbers::pi), s(0.01, 0.6);
  for (int k = 0; k < 200; ++k) {
    const Detection d = box({0.1, 0.2}, {s(rng), s(rng), 0.1}, u(rng));
    const double a = u(rng);
    const Eigen::Vector2d dir(std::cos(a), std::sin(a));
    const Eigen::Vector2d ex(std::cos(d.yaw), std::sin(d.yaw)), ey(-std::sin(d.yaw), std::cos(d.yaw));
    double best = -1;
    for (const double sx : {-0.5, 0.5}) {
      for (const double sy : {-0.5, 0.5})
        best = std::max(best, dir.dot(sx * d.size.x() * ex + sy * d.size.y() * ey));
    }
    ASSERT_NEAR(placement::half_extent_along(d, dir), best, 1e-12);
  }
}

TEST(RelationTarget, DirectionOfEveryPlanarRelation) {
  const Detection anchor = box({0.1, -0.2}, {0.3, 0.2, 0.1}, 0.3);
  const Eigen::Vector3d mug(0.12, 0.09, 0.1);
  for (const Relation r : kAllRelations) {
    SCOPED_TRACE(std::string(to_string(r)));
    const Eigen::Vector3d t = placement::relation_target(anchor, r, mug);
    if (r == Relation::On) {
      EXPECT_NEAR(t.x(), 0.1, 1e-12);
      EXPECT_NEAR(t.y(), -0.2, 1e-12);
      EXPECT_NEAR(t.z(), 0.1, 1e-12);  // the anchor's top
      continue;
    }
    const double angle = *relation_angle(r);
    const Eigen::Vector2d offset = t.head<2>() - anchor.center.head<2>();
    const double error = std::remainder(std::atan2(offset.y(), offset.x()) - angle, 2 * std::numbers::pi);
    EXPECT_LT(std::abs(error), 1e-9);
    EXPECT_EQ(relation_for_angle(std::atan2(offset.y(), offset.x())), r);
    EXPECT_DOUBLE_EQ(t.z(), 0.0);
    // Clear of the anchor: half its extent, half the object's narrow side, the gaps.
    const Eigen::Vector2d dir(std::cos(angle), std::sin(angle));
    const double expected =
        placement::half_extent_along(anchor, dir) + 0.045 + 0.03 + 0.1 * std::hypot(0.3, 0.2);
    EXPECT_NEAR(offset.norm(), expected, 1e-12);
  }
}

TEST(RelationTarget, DistanceGrowsWithAnchorAndObject) {
  const Eigen::Vector3d mug(0.1, 0.1, 0.1), book(0.15, 0.25, 0.05);
  for (const Relation r : kAllRelations) {
    if (r == Relation::On) continue;
    SCOPED_TRACE(std::string(to_string(r)));
    const Detection small = box({0, 0}, {0.1, 0.1, 0.1}, 0.2), large = box({0, 0}, {0.4, 0.3, 0.1}, 0.2);
    const double d_small = placement::relation_target(small, r, mug).head<2>().norm();
    const double d_large = relation_target(large, r, mug).head<2>().norm();
    EXPECT_GT(d_large, d_small + 0.05);
    EXPECT_GT(relation_target(small, r, book).head<2>().norm(), d_small + 0.02);  // narrow side 0.15 vs 0.10
    // The gap options add up as documented.
    placement::TargetOptions none;
    none.gap = 0;
    none.gap_scale = 0;
    placement::TargetOptions more;
    more.gap = 0.1;
    more.gap_scale = 0.5;
    const double d0 = relation_target(large, r, mug, none).head<2>().norm();
    EXPECT_NEAR(relation_target(large, r, mug, more).head<2>().norm() - d0, 0.1 + 0.5 * 0.5, 1e-12);
    EXPECT_NEAR(d0,
                placement::half_extent_along(
                    large, Eigen::Vector2d(std::cos(*relation_angle(r)), std::sin(*relation_angle(r)))) +
                    0.05,
                1e-12);
  }
}

// GCC 12 sees an Eigen vector copied from an initializer list as "maybe
// uninitialized" after inlining; every element here is written first.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
TEST(ComposeFine, SingleMapUnchangedIntersectionRanksFirst) {
  const Eigen::VectorXd a = (Eigen::VectorXd(4) << 0.9, 0.9, 0.0, 0.0).finished();
  const Eigen::VectorXd b = (Eigen::VectorXd(4) << 0.9, 0.0, 0.9, 0.0).finished();
  const Eigen::VectorXd single = placement::compose_fine({a});
  EXPECT_EQ(single, a);
  EXPECT_EQ(compose_fine({}).size(), 0);
  const Eigen::VectorXd fine = compose_fine({a, b});
  ASSERT_EQ(fine.size(), 4);
  EXPECT_GT(fine(0), fine(1));  // both relations hold there
  EXPECT_GT(fine(0), fine(2));
  EXPECT_NEAR(fine(1), fine(2), 1e-15);
  EXPECT_GT(fine(1), fine(3));
  EXPECT_NEAR(fine(0), 0.9, 1e-12);  // max over maps of (m + mean)/2
  EXPECT_NEAR(fine(1), 0.5 * (0.9 + 0.45), 1e-12);
  EXPECT_NEAR(fine(3), 0.0, 1e-15);
  // Random maps: in [0, 1], between the mean and the maximum.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Eigen::VectorXd> maps(3, Eigen::VectorXd::Zero(500));
  for (auto& m : maps) {
    for (Eigen::Index i = 0; i < m.size(); ++i) m(i) = u(rng);
  }
  const Eigen::VectorXd f = compose_fine(maps);
  const Eigen::VectorXd mean = (maps[0] + maps[1] + maps[2]) / 3;
  const Eigen::VectorXd max = maps[0].cwiseMax(maps[1]).cwiseMax(maps[2]);
  for (Eigen::Index i = 0; i < f.size(); ++i) {
    ASSERT_GE(f(i), 0.0);
    ASSERT_LE(f(i), 1.0);
    ASSERT_GE(f(i), mean(i) - 1e-12);
    ASSERT_LE(f(i), max(i) + 1e-12);
  }
}
#pragma GCC diagnostic pop

// A 1.2 x 0.6 m grid of points (1 cm) and a fine map of two label blobs.
struct TwoBlobs {
  Eigen::Matrix3Xd points;
  Eigen::VectorXd fine;
  Eigen::Vector3d left{-0.3, 0.05, 0.0}, right{0.32, -0.1, 0.0};
  explicit TwoBlobs(double right_peak = 1.0) {
    const int nx = 121, ny = 61;
    points.resize(3, nx * ny);
    fine.resize(nx * ny);
    for (int i = 0; i < nx; ++i) {
      for (int j = 0; j < ny; ++j) {
        const Eigen::Vector3d p(-0.6 + 0.01 * i, -0.3 + 0.01 * j, 0.0);
        points.col(i * ny + j) = p;
        fine(i * ny + j) = std::max(affordance_label((p - left).norm(), 0.1),
                                    right_peak * affordance_label((p - right).norm(), 0.1));
      }
    }
  }
};

TEST(ComposeCoarse, CentresNearTwoSeparatedBlobs) {
  const TwoBlobs blobs;
  const placement::CoarseMap coarse = compose_coarse(blobs.points, blobs.fine);
  ASSERT_EQ(coarse.centers.cols(), 2);
  ASSERT_EQ(coarse.values.size(), blobs.points.cols());
  const Eigen::Vector3d c0 = coarse.centers.col(0), c1 = coarse.centers.col(1);
  const double straight = (c0 - blobs.left).norm() + (c1 - blobs.right).norm();
  const double crossed = (c0 - blobs.right).norm() + (c1 - blobs.left).norm();
  EXPECT_LT(std::min(straight, crossed), 0.02) << "centres " << c0.transpose() << " / " << c1.transpose();
  EXPECT_GE(coarse.values.minCoeff(), 0.0);
  EXPECT_LE(coarse.values.maxCoeff(), 1.0);
  // Activation 1 at a centre, falling with the distance to the nearest one.
  for (int c = 0; c < 2; ++c) {
    Eigen::Index nearest = 0;
    (blobs.points.colwise() - coarse.centers.col(c)).colwise().norm().minCoeff(&nearest);
    EXPECT_GT(coarse.values(nearest), 0.9);
  }
  Eigen::Index far = 0;
  (blobs.points.colwise() - Eigen::Vector3d(0.0, 0.3, 0.0)).colwise().norm().minCoeff(&far);
  EXPECT_DOUBLE_EQ(coarse.values(far), 0.0);
}

TEST(ComposeCoarse, DeterministicFromTheSeedAndRankedByAffordance) {
  const TwoBlobs blobs(0.9);
  placement::CoarseOptions options;
  options.seed = 11;
  const placement::CoarseMap a = compose_coarse(blobs.points, blobs.fine, options);
  const placement::CoarseMap b = compose_coarse(blobs.points, blobs.fine, options);
  EXPECT_EQ(a.centers, b.centers);
  EXPECT_EQ(a.values, b.values);
  // The kept centre with top_k = 1 is the blob of the higher mean affordance.
  options.top_k = 1;
  const placement::CoarseMap one = compose_coarse(blobs.points, blobs.fine, options);
  ASSERT_EQ(one.centers.cols(), 1);
  EXPECT_LT((one.centers.col(0) - blobs.left).norm(), 0.02);
  Eigen::Index at_right = 0;
  (blobs.points.colwise() - blobs.right).colwise().norm().minCoeff(&at_right);
  EXPECT_DOUBLE_EQ(one.values(at_right), 0.0);
  // Sizes must agree; a zero map gives a zero coarse map.
  EXPECT_THROW((void)placement::compose_coarse(blobs.points, Eigen::VectorXd::Ones(3)), InputError);
  const placement::CoarseMap zero = compose_coarse(blobs.points, Eigen::VectorXd::Zero(blobs.points.cols()));
  EXPECT_DOUBLE_EQ(zero.values.cwiseAbs().maxCoeff(), 0.0);
}

}  // namespace
}  // namespace gopla::test
