// The recogniser's appearance descriptor (gopla/geometry/appearance_descriptor.hpp)
// and the object descriptor that joins it to the shape's: a plain surface
// under any shading reads as plain, a printed one as printed, whatever the
// exposure; bad input is refused.
#include <gtest/gtest.h>

#include <random>

#include "gopla/geometry/object_descriptor.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::geometry {
namespace {

// n pixels of `colour` shaded from 0.3 to 1.0 of its value (faces turned from the light).
RgbPoints shaded(const Eigen::Vector3f& colour, int n, float exposure = 1.0f) {
  RgbPoints out(3, n);
  for (int i = 0; i < n; ++i) {
    const float shade = 0.3f + 0.7f * static_cast<float>(i % 50) / 49.0f;
    out.col(i) = (colour * shade * exposure).array().round().min(255).cast<std::uint8_t>();
  }
  return out;
}

TEST(AppearanceDescriptor, PlainUnderShadingIsPlainAndPrintIsNot) {
  const std::vector<float> plain = appearance_descriptor(shaded({200, 60, 40}, 1000));
  ASSERT_EQ(plain.size(), static_cast<std::size_t>(kAppearanceDescriptorSize));
  EXPECT_LT(plain[0], 0.01f);
  EXPECT_LT(plain[2], 0.02f);
  EXPECT_EQ(plain[3], 0.0f);
  EXPECT_GT(plain[4], 0.3f);  // the shading's intensity spread is still there
  EXPECT_GT(plain[7], 0.6f);  // saturated red

  // Half red, a quarter yellow, a quarter dark blue lettering.
  RgbPoints printed(3, 1000);
  const RgbPoints red = shaded({200, 60, 40}, 500), yellow = shaded({230, 210, 40}, 250),
                  blue = shaded({20, 30, 90}, 250);
  printed << red, yellow, blue;
  const std::vector<float> p = appearance_descriptor(printed);
  EXPECT_GT(p[1], 0.06f);
  EXPECT_GT(p[2], 0.3f);
  EXPECT_GT(p[3], 0.2f);

  // A dimmer frame (a third of the light) describes the plain surface alike.
  const std::vector<float> dim = appearance_descriptor(shaded({200, 60, 40}, 1000, 0.35f));
  for (int k : {0, 2, 3})
    EXPECT_NEAR(dim[static_cast<std::size_t>(k)], plain[static_cast<std::size_t>(k)], 0.02f);
  EXPECT_NEAR(dim[4], plain[4], 0.05f);
}

TEST(AppearanceDescriptor, BadInputAndInstanceColours) {
  EXPECT_THROW((void)appearance_descriptor(RgbPoints(3, 5)), InputError);
  // All black: no chromaticity, no failure.
  const std::vector<float> black = appearance_descriptor(RgbPoints::Zero(3, 100));
  for (float v : black) EXPECT_TRUE(std::isfinite(v));

  Scene scene;
  scene.support_instance = 1;
  scene.cloud.xyz = Eigen::Matrix3Xf::Zero(3, 4);
  scene.cloud.rgb = RgbPoints(3, 4);
  scene.cloud.rgb << 1, 2, 3, 4, 1, 2, 3, 4, 1, 2, 3, 4;
  scene.cloud.instance = Eigen::VectorXi(4);
  scene.cloud.instance << 1, 5, 0, 5;
  const auto colours = instance_colours(scene);
  ASSERT_EQ(colours.size(), 1U);  // neither the support nor "none"
  ASSERT_EQ(colours.at(5).cols(), 2);
  EXPECT_EQ(colours.at(5)(0, 1), 4);
  scene.cloud.rgb.resize(3, 0);
  EXPECT_TRUE(instance_colours(scene).empty());
}

TEST(ObjectDescriptor, ShapeThenAppearanceAndPlainWithoutColours) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-0.05f, 0.05f), h(0.0f, 0.1f);
  Eigen::Matrix3Xf points(3, 600);
  for (int i = 0; i < 600; ++i) points.col(i) << u(rng), u(rng), h(rng);
  const RgbPoints colours = shaded({30, 160, 60}, 600);
  const std::vector<float> d = object_descriptor(points, &colours);
  ASSERT_EQ(d.size(), static_cast<std::size_t>(kObjectDescriptorSize));
  const std::vector<float> shape = shape_descriptor(points);
  for (int k = 0; k < kShapeDescriptorSize; ++k)
    EXPECT_EQ(d[static_cast<std::size_t>(k)], shape[static_cast<std::size_t>(k)]);
  const std::vector<float> appearance = appearance_descriptor(colours);
  for (int k = 0; k < kAppearanceDescriptorSize; ++k)
    EXPECT_EQ(d[static_cast<std::size_t>(kShapeDescriptorSize + k)], appearance[static_cast<std::size_t>(k)]);
  const std::vector<float> bare = object_descriptor(points, nullptr);
  for (int k = kShapeDescriptorSize; k < kObjectDescriptorSize; ++k)
    EXPECT_EQ(bare[static_cast<std::size_t>(k)], 0.0f);
  const RgbPoints wrong = colours.leftCols(10);
  EXPECT_THROW((void)object_descriptor(points, &wrong), InputError);
}

}  // namespace
}  // namespace gopla::geometry
