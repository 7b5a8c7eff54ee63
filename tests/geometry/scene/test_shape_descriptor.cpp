// The recogniser's shape descriptor (gopla/geometry/shape_descriptor.hpp) on
// surfaces sampled analytically: sizes read back, a box told from a cylinder
// by its footprint and its side normals, a lying box from a standing one, and
// the same answer whatever the object's yaw and place on the support.
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "gopla/geometry/shape_descriptor.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::geometry {
namespace {

// The faces a camera above and in front sees of a w x d x h box on z = 0: top, front (-y), right (+x).
Eigen::Matrix3Xf box_view(double w, double d, double h, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Eigen::Vector3f> p;
  const double step = 0.003;
  for (double a = 0; a < w; a += step)
    for (double b = 0; b < d; b += step) p.emplace_back(a - w / 2, b - d / 2, h);  // top
  for (double a = 0; a < w; a += step)
    for (double c = 0; c < h; c += step) p.emplace_back(a - w / 2, -d / 2, c);  // front
  for (double b = 0; b < d; b += step)
    for (double c = 0; c < h; c += step) p.emplace_back(w / 2, b - d / 2, c);  // right
  Eigen::Matrix3Xf out(3, static_cast<Eigen::Index>(p.size()));
  for (std::size_t i = 0; i < p.size(); ++i)
    out.col(static_cast<Eigen::Index>(i)) = p[i] + Eigen::Vector3f::Constant(0.0005F * float(u(rng) - 0.5));
  return out;
}

// The front half and the top of a cylinder of radius r, height h.
Eigen::Matrix3Xf cylinder_view(double r, double h) {
  std::vector<Eigen::Vector3f> p;
  for (double a = std::numbers::pi; a < 2 * std::numbers::pi; a += 0.003 / r)
    for (double c = 0; c < h; c += 0.003) p.emplace_back(r * std::cos(a), r * std::sin(a), c);
  for (double x = -r; x <= r; x += 0.003)
    for (double y = -r; y <= r; y += 0.003)
      if (x * x + y * y <= r * r) p.emplace_back(x, y, h);
  Eigen::Matrix3Xf out(3, static_cast<Eigen::Index>(p.size()));
  for (std::size_t i = 0; i < p.size(); ++i) out.col(static_cast<Eigen::Index>(i)) = p[i];
  return out;
}

Eigen::Matrix3Xf turned(const Eigen::Matrix3Xf& p, double yaw, const Eigen::Vector3f& shift) {
  const Eigen::Matrix3f R =
      Eigen::AngleAxisf(static_cast<float>(yaw), Eigen::Vector3f::UnitZ()).toRotationMatrix();
  return (R * p).colwise() + shift;
}

TEST(ShapeDescriptor, ReadsTheSizesOfABox) {
  const std::vector<float> d = shape_descriptor(box_view(0.20, 0.08, 0.30, 1));
  ASSERT_EQ(d.size(), static_cast<std::size_t>(kShapeDescriptorSize));
  EXPECT_NEAR(d[3], 0.20, 0.01);  // footprint long side
  EXPECT_NEAR(d[4], 0.08, 0.01);
  EXPECT_NEAR(d[5], 0.30, 0.015);  // height range
  EXPECT_NEAR(d[6], 0.0, 0.01);    // stands on the support
  EXPECT_NEAR(d[0], 0.30, 0.02);   // longest principal extent: the height
  EXPECT_GT(d[9], 0.9);            // ... which is vertical: standing
  EXPECT_GT(d[8], 0.95);           // the footprint fills its rectangle
}

TEST(ShapeDescriptor, TellsACylinderFromABox) {
  const std::vector<float> box = shape_descriptor(box_view(0.1, 0.1, 0.15, 2));
  const std::vector<float> can = shape_descriptor(cylinder_view(0.05, 0.15));
  EXPECT_NEAR(can[8], std::numbers::pi / 4, 0.06);  // a disc fills pi/4 of its square
  EXPECT_GT(box[8], 0.95);
  // Side normals: a box's gather in one bin of the rectangle's axes, a cylinder's spread.
  EXPECT_GT(box[30], 0.8);
  EXPECT_LT(can[30], 0.5);
}

TEST(ShapeDescriptor, ALyingBoxIsToldFromAStandingOne) {
  const std::vector<float> standing = shape_descriptor(box_view(0.20, 0.07, 0.30, 3));
  const std::vector<float> lying = shape_descriptor(box_view(0.30, 0.20, 0.07, 3));
  // The same principal extents, another height and posture.
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(standing[k], lying[k], 0.02) << k;
  EXPECT_NEAR(lying[5], 0.07, 0.01);
  EXPECT_LT(lying[9], 0.2);
  EXPECT_GT(lying[34], standing[34]);  // mostly flat top
}

TEST(ShapeDescriptor, IsTheSameWhateverTheYawAndPlace) {
  const Eigen::Matrix3Xf p = box_view(0.18, 0.12, 0.10, 4);
  const std::vector<float> a = shape_descriptor(p);
  const std::vector<float> b = shape_descriptor(turned(p, 0.7, Eigen::Vector3f(0.3F, -0.2F, 0.0F)));
  for (int k = 0; k < kShapeDescriptorSize; ++k) {
    if (k >= 10 && k < 20) continue;  // normal histograms: the voxel grid falls differently
    // Shares of points move a little with the grid too (top against sides).
    const double tolerance = k >= 20 ? 0.06 : 0.03;
    EXPECT_NEAR(a[static_cast<std::size_t>(k)], b[static_cast<std::size_t>(k)], tolerance) << "entry " << k;
  }
}

TEST(ShapeDescriptor, RefusesTooFewOrNonFinitePoints) {
  EXPECT_THROW((void)shape_descriptor(Eigen::Matrix3Xf::Zero(3, 5)), InputError);
  Eigen::Matrix3Xf p = box_view(0.1, 0.1, 0.1, 5);
  p(1, 3) = std::nanf("");
  EXPECT_THROW((void)shape_descriptor(p), InputError);
}

}  // namespace
}  // namespace gopla::geometry
