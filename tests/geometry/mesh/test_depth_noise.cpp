// The Kinect-class depth-noise model: axial sigma(z) (Nguyen et al. 2012),
// disparity quantisation, edge drop-out, range, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "gopla/geometry/depth_noise.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::geometry {
namespace {

CameraIntrinsics camera() {
  CameraIntrinsics c;
  c.fx = c.fy = 525.0;
  c.cx = 319.5;
  c.cy = 239.5;
  c.width = 640;
  c.height = 480;
  return c;
}

DepthNoiseOptions axial_only() {
  DepthNoiseOptions o;
  o.lateral_sigma_px = 0;
  o.quantisation = DepthQuantisation::None;
  o.edge_dropout = 0;
  return o;
}

TEST(DepthNoise, AxialSigmaFollowsNguyen) {
  const DepthNoiseOptions o;
  EXPECT_DOUBLE_EQ(axial_sigma(o, 0.4), 0.0012);
  EXPECT_NEAR(axial_sigma(o, 1.4), 0.0031, 1e-12);
  EXPECT_NEAR(axial_sigma(o, 3.0), 0.0012 + 0.0019 * 2.6 * 2.6, 1e-12);
}

TEST(DepthNoise, MeasuredSpreadMatchesSigmaAtOneAndTwoMetres) {
  for (const double z : {1.0, 2.0}) {
    DepthImage depth(640, 480, 1, static_cast<std::uint16_t>(z * 1000));
    add_depth_noise(depth, camera(), axial_only(), 21);
    double sum = 0, sum2 = 0;
    for (const std::uint16_t d : depth.data) {
      ASSERT_GT(d, 0);
      const double e = d * 1e-3 - z;
      sum += e;
      sum2 += e * e;
    }
    const double n = static_cast<double>(depth.data.size());
    const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
    // Rounding to millimetres adds 1/12 mm^2 of variance.
    const double expected = std::sqrt(std::pow(axial_sigma(axial_only(), z), 2) + 1e-6 / 12);
    EXPECT_NEAR(sd, expected, 0.03 * expected) << "z = " << z;
    EXPECT_NEAR(mean, 0.0, 5e-5) << "z = " << z;
  }
}

TEST(DepthNoise, DisparityQuantisationSteps) {
  const DepthNoiseOptions o;
  const double fb = o.disparity_focal_px * o.baseline;
  for (const double z : {0.6, 1.0, 1.7, 2.5, 4.0}) {
    const double q = quantise_depth(o, z);
    const double disparity = fb / q;
    EXPECT_NEAR(disparity / o.disparity_step_px, std::round(disparity / o.disparity_step_px), 1e-6) << z;
    // Within half a step of the truth; the step is z^2 step_px / (f b).
    const double step = z * z * o.disparity_step_px / fb;
    EXPECT_LE(std::abs(q - z), 0.5 * step * 1.01) << z;
  }
  EXPECT_NEAR(1.0 * 1.0 * o.disparity_step_px / fb, 0.00287, 0.0001);  // ~3 mm at 1 m
  // An image of a smooth ramp comes back in discrete levels, coarser far away.
  DepthNoiseOptions q = axial_only();
  q.quantisation = DepthQuantisation::Disparity;
  q.axial_a = q.axial_b = 0;
  DepthImage ramp(640, 480);
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) ramp.at(u, v) = static_cast<std::uint16_t>(1000 + 2 * u);  // 1.0 .. 2.28 m
  }
  add_depth_noise(ramp, camera(), q, 1);
  std::set<std::uint16_t> near_levels, far_levels;
  for (int u = 0; u < 100; ++u) near_levels.insert(ramp.at(u, 10));
  for (int u = 540; u < 640; ++u) far_levels.insert(ramp.at(u, 10));
  EXPECT_LT(near_levels.size(), 100u);
  EXPECT_LT(far_levels.size(), near_levels.size());
}

TEST(DepthNoise, EdgesDropOutInteriorsDoNot) {
  DepthNoiseOptions o = axial_only();
  o.axial_a = o.axial_b = 0;
  o.edge_dropout = 0.5;
  DepthImage step(640, 480);
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) step.at(u, v) = u < 320 ? 1000 : 1500;
  }
  DepthImage noisy = step;
  add_depth_noise(noisy, camera(), o, 8);
  int dropped_at_edge = 0;
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      const bool edge = u == 319 || u == 320;
      if (edge) {
        dropped_at_edge += noisy.at(u, v) == 0 ? 1 : 0;
      } else {
        ASSERT_EQ(noisy.at(u, v), step.at(u, v)) << u << "," << v;
      }
    }
  }
  EXPECT_NEAR(dropped_at_edge / 960.0, 0.5, 0.06);
  // Pixels next to invalid ones are edges too.
  DepthImage hole(640, 480, 1, 1000);
  hole.at(100, 100) = 0;
  o.edge_dropout = 1.0;
  add_depth_noise(hole, camera(), o, 8);
  EXPECT_EQ(hole.at(100, 100), 0);
  EXPECT_EQ(hole.at(101, 100), 0);
  EXPECT_EQ(hole.at(100, 99), 0);
  EXPECT_EQ(hole.at(102, 100), 1000);
}

TEST(DepthNoise, RangeLimitsAndInvalidPixels) {
  DepthImage depth(640, 480, 1, 1000);
  depth.at(0, 0) = 300;   // too near
  depth.at(1, 0) = 5000;  // too far
  depth.at(2, 0) = 0;     // invalid stays invalid
  DepthNoiseOptions o = axial_only();
  o.axial_a = o.axial_b = 0;
  add_depth_noise(depth, camera(), o, 3);
  EXPECT_EQ(depth.at(0, 0), 0);
  EXPECT_EQ(depth.at(1, 0), 0);
  EXPECT_EQ(depth.at(2, 0), 0);
  EXPECT_EQ(depth.at(3, 3), 1000);
}

TEST(DepthNoise, LateralNoiseJaggsBoundaries) {
  DepthNoiseOptions o = axial_only();
  o.axial_a = o.axial_b = 0;
  o.lateral_sigma_px = 0.8;
  DepthImage step(640, 480);
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) step.at(u, v) = u < 320 ? 1000 : 1500;
  }
  DepthImage noisy = step;
  add_depth_noise(noisy, camera(), o, 4);
  int swapped = 0;
  for (int v = 0; v < 480; ++v) {
    swapped += noisy.at(319, v) == 1500 ? 1 : 0;
    swapped += noisy.at(320, v) == 1000 ? 1 : 0;
    ASSERT_EQ(noisy.at(100, v), 1000);
    ASSERT_EQ(noisy.at(600, v), 1500);
  }
  // P(offset >= 0.5 px one way) = P(N(0, 0.8) > 0.5) = 0.27.
  EXPECT_NEAR(swapped / 960.0, 0.27, 0.05);
}

TEST(DepthNoise, DeterministicFromTheSeed) {
  DepthImage base(640, 480, 1, 1200);
  DepthImage a = base, b = base, c = base;
  const DepthNoiseOptions o;
  add_depth_noise(a, camera(), o, 5);
  add_depth_noise(b, camera(), o, 5);
  add_depth_noise(c, camera(), o, 6);
  EXPECT_TRUE(a.data == b.data);
  EXPECT_FALSE(a.data == c.data);
}

TEST(DepthNoise, InstanceIdsMoveWithTheirDepth) {
  // An object (id 5) at 1 m on the left half, the background (id 0) at 2 m:
  // after lateral noise every valid pixel's id names the surface whose depth
  // it reads; the depth is exactly as without the instance image.
  DepthImage depth(640, 480, 1, 2000);
  InstanceImage ids(640, 480, 1, 0);
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 320; ++u) {
      depth.data[static_cast<std::size_t>(v) * 640 + u] = 1000;
      ids.data[static_cast<std::size_t>(v) * 640 + u] = 5;
    }
  DepthNoiseOptions o;
  o.edge_dropout = 0;
  DepthImage alone = depth;
  add_depth_noise(alone, camera(), o, 9);
  add_depth_noise(depth, camera(), o, 9, &ids);
  EXPECT_TRUE(alone.data == depth.data);
  int moved = 0;
  for (std::size_t p = 0; p < depth.data.size(); ++p) {
    if (depth.data[p] == 0) continue;
    const bool near = depth.data[p] < 1500;
    ASSERT_EQ(ids.data[p], near ? 5 : 0) << "pixel " << p << " depth " << depth.data[p];
    moved += (p % 640 >= 320) == near ? 1 : 0;  // read across the boundary
  }
  EXPECT_GT(moved, 100);  // the boundary is jagged: the test exercises the move
  InstanceImage wrong(320, 240, 1, 0);
  EXPECT_THROW(add_depth_noise(depth, camera(), o, 9, &wrong), InputError);
}

TEST(DepthNoise, CorrelatedAxialNoiseKeepsSigmaAndSmoothsTheSurface) {
  // A flat wall at 1 m with axial noise only. Shared over 9x9 blocks, each
  // pixel's error keeps the model's sigma, but neighbours now agree: the
  // pixel-to-pixel difference shrinks from sqrt(2) sigma (independent) to
  // about sqrt(2/9) sigma (8 of the 9 columns of the block are shared).
  auto spread = [](int r, double& sd, double& step_sd) {
    DepthNoiseOptions o = axial_only();
    o.axial_correlation_px = r;
    // Metres in the depth unit: 0.1 mm, so rounding does not hide the steps.
    CameraIntrinsics c = camera();
    c.depth_scale = 1e-4;
    DepthImage wall(640, 480, 1, 10000);
    add_depth_noise(wall, c, o, 3);
    double sum2 = 0, step2 = 0;
    int steps = 0;
    for (int v = 0; v < 480; ++v)
      for (int u = 0; u < 640; ++u) {
        const double e = wall.data[static_cast<std::size_t>(v) * 640 + u] * 1e-4 - 1.0;
        sum2 += e * e;
        if (u > 0 && u < 639 && v > 0 && v < 479) {
          const double left = wall.data[static_cast<std::size_t>(v) * 640 + u - 1] * 1e-4 - 1.0;
          step2 += (e - left) * (e - left);
          ++steps;
        }
      }
    sd = std::sqrt(sum2 / (640.0 * 480.0));
    step_sd = std::sqrt(step2 / steps);
  };
  const double sigma = axial_sigma(axial_only(), 1.0);
  double sd0 = 0, step0 = 0, sd4 = 0, step4 = 0;
  spread(0, sd0, step0);
  spread(4, sd4, step4);
  EXPECT_NEAR(sd0, sigma, 0.05 * sigma);
  EXPECT_NEAR(sd4, sigma, 0.1 * sigma);
  EXPECT_NEAR(step0, std::sqrt(2.0) * sigma, 0.05 * sigma);
  EXPECT_NEAR(step4, std::sqrt(2.0 / 9.0) * sigma, 0.1 * sigma);
  DepthImage wall(640, 480, 1, 1200);
  DepthNoiseOptions negative;
  negative.axial_correlation_px = -1;
  EXPECT_THROW(add_depth_noise(wall, camera(), negative, 8), InputError);
}

TEST(DepthNoise, RejectsAMismatchedImage) {
  DepthImage small(320, 240, 1, 1000);
  EXPECT_THROW(add_depth_noise(small, camera(), DepthNoiseOptions{}, 1), InputError);
}

}  // namespace
}  // namespace gopla::geometry
