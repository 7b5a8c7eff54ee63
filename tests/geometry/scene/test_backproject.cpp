// Back-projection: every valid pixel becomes a point that re-projects onto it.
#include <gtest/gtest.h>

#include "gopla/geometry/backproject.hpp"
#include "gopla/kernel/error.hpp"

namespace {

using gopla::Frame;
using gopla::geometry::backproject;

Frame test_frame() {
  Frame frame;
  frame.camera = {520.0, 530.0, 321.3, 238.7, 64, 48};
  frame.depth = gopla::DepthImage(64, 48);
  frame.rgb = gopla::RgbImage(64, 48, 3);
  frame.instances = gopla::InstanceImage(64, 48);
  for (int v = 0; v < 48; ++v) {
    for (int u = 0; u < 64; ++u) {
      frame.depth.at(u, v) = static_cast<std::uint16_t>((u + v) % 7 == 0 ? 0 : 400 + 13 * u + 7 * v);
      frame.instances.at(u, v) = static_cast<std::uint16_t>(u / 16);
      for (int c = 0; c < 3; ++c) frame.rgb.at(u, v, c) = static_cast<std::uint8_t>(u * 3 + v + c);
    }
  }
  return frame;
}

TEST(BackProject, RoundTripReprojectsOntoThePixel) {
  const Frame frame = test_frame();
  const gopla::PointCloud cloud = backproject(frame);
  long expected = 0;
  for (auto d : frame.depth.data) expected += d != 0;
  ASSERT_EQ(cloud.size(), expected);
  ASSERT_TRUE(cloud.has_rgb());
  ASSERT_TRUE(cloud.has_instance());
  // Row-major order over the valid pixels: walk them again and compare.
  Eigen::Index k = 0;
  for (int v = 0; v < 48; ++v) {
    for (int u = 0; u < 64; ++u) {
      if (frame.depth.at(u, v) == 0) continue;
      const Eigen::Vector3d p = cloud.xyz.col(k).cast<double>();
      EXPECT_NEAR(p.z(), frame.depth.at(u, v) * 0.001, 1e-6);
      const Eigen::Vector2d px = frame.camera.project(p);
      EXPECT_NEAR(px.x(), u, 1e-3);
      EXPECT_NEAR(px.y(), v, 1e-3);
      EXPECT_EQ(cloud.instance(k), frame.instances.at(u, v));
      EXPECT_EQ(cloud.rgb(1, k), frame.rgb.at(u, v, 1));
      ++k;
    }
  }
}

TEST(BackProject, RangeAndStride) {
  const Frame frame = test_frame();
  const gopla::PointCloud near = backproject(frame, 1, 0.05, 0.6);
  EXPECT_GT(near.size(), 0);
  EXPECT_LE(near.xyz.row(2).maxCoeff(), 0.6f + 1e-6f);
  const gopla::PointCloud sparse = backproject(frame, 4);
  EXPECT_LT(sparse.size(), backproject(frame).size() / 10);
  EXPECT_EQ(backproject(frame, 1, 2.0, 1.0).size(), 0);
}

TEST(BackProject, RejectsMismatchedDepth) {
  Frame frame = test_frame();
  frame.depth = gopla::DepthImage(32, 48);
  EXPECT_THROW((void)backproject(frame), gopla::InputError);
  frame.camera.fx = 0;
  EXPECT_THROW((void)backproject(frame), gopla::InputError);
}

}  // namespace
