// The shared builder's pieces alone: colour names of known RGB values (and of
// shaded and under-exposed ones), majority vote, minimum-area rectangles.
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include "gopla/geometry/colour_names.hpp"
#include "gopla/geometry/oriented_box.hpp"

namespace gopla::detectors {

using geometry::colour_name;
using geometry::colour_palette;
using geometry::dominant_colour;
using geometry::light_balance;
using geometry::LightBalance;
using geometry::min_area_rect;
using geometry::OrientedRect;
using geometry::white_level;
namespace {

struct Named {
  std::uint8_t r, g, b;
  const char* name;
};

TEST(ColourNames, KnownValues) {
  const Named cases[] = {
      {255, 0, 0, "red"},      {180, 20, 30, "red"},     {255, 140, 0, "orange"},  {255, 165, 0, "orange"},
      {255, 255, 0, "yellow"}, {230, 210, 40, "yellow"}, {0, 200, 0, "green"},     {40, 160, 60, "green"},
      {0, 160, 80, "green"},   {0, 0, 255, "blue"},      {30, 144, 255, "blue"},   {0, 200, 255, "blue"},
      {128, 0, 128, "purple"}, {148, 0, 211, "purple"},  {255, 105, 180, "pink"},  {255, 182, 193, "pink"},
      {255, 0, 255, "pink"},   {139, 69, 19, "brown"},   {160, 120, 80, "brown"},  {200, 160, 110, "brown"},
      {0, 0, 0, "black"},      {30, 30, 35, "black"},    {255, 255, 255, "white"}, {240, 240, 230, "white"},
      {128, 128, 128, "grey"}, {90, 95, 100, "grey"},
  };
  for (const Named& c : cases) {
    EXPECT_EQ(colour_name(c.r, c.g, c.b), c.name) << int{c.r} << " " << int{c.g} << " " << int{c.b};
  }
}

TEST(ColourNames, ShadingKeepsChromaticNames) {
  // Lambert shading scales all three channels; hue and saturation stay.
  for (const Named& c : {Named{220, 30, 30, "red"}, Named{30, 60, 220, "blue"}, Named{40, 180, 60, "green"},
                         Named{230, 210, 40, "yellow"}}) {
    for (const double shade : {1.0, 0.8, 0.6}) {
      const auto s = [&](std::uint8_t v) { return static_cast<std::uint8_t>(std::lround(v * shade)); };
      EXPECT_EQ(colour_name(s(c.r), s(c.g), s(c.b)), c.name) << c.name << " at shade " << shade;
    }
  }
}

TEST(ColourNames, WhiteLevelForUnderExposedFrames) {
  // A white mug in an mOSD frame: about (117, 104, 106) where the brightest surfaces reach 196.
  EXPECT_EQ(colour_name(117, 104, 106), "grey");
  EXPECT_EQ(colour_name(117, 104, 106, 196 / 255.0), "white");
  std::vector<std::uint8_t> image(3 * 1000, 100);
  for (int i = 0; i < 30; ++i) image[3 * i] = 200;  // 3 % bright pixels: the 98th percentile is bright
  EXPECT_NEAR(white_level(image), 200 / 255.0, 1e-9);
  EXPECT_EQ(white_level({}), 1.0);
  EXPECT_EQ(white_level(std::vector<std::uint8_t>(300, 10)),
            0.25);  // a dark frame is not stretched without bound
}

TEST(ColourNames, TheLightsBalanceMakesAWarmLitWallWhite) {
  // A white wall under a warm (about 3000 K) light, and a blue box: the
  // brightest pixels are the wall's, warm (R > G > B), so they are taken for
  // the light, and half of its cast is corrected.
  std::vector<std::uint8_t> image;
  for (int i = 0; i < 1000; ++i) image.insert(image.end(), {240, 204, 156});
  for (int i = 0; i < 1000; ++i) image.insert(image.end(), {30, 50, 150});
  const LightBalance light = light_balance(image);
  EXPECT_FLOAT_EQ(light.gain[0], 1.0f);
  EXPECT_NEAR(light.gain[2], std::sqrt(240.0 / 156.0), 1e-4);
  Eigen::Matrix<std::uint8_t, 3, Eigen::Dynamic> wall(3, 4);
  for (int i = 0; i < 4; ++i) wall.col(i) << 240, 204, 156;
  EXPECT_EQ(dominant_colour(wall, 1.0), "brown");  // as the camera saw it
  EXPECT_EQ(dominant_colour(wall, 1.0, light), "white");
}

TEST(ColourNames, ABrightColouredObjectIsNotTakenForTheLight) {
  // The brightest pixels are a yellow box's (saturation 0.8): no correction.
  std::vector<std::uint8_t> image;
  for (int i = 0; i < 1000; ++i) image.insert(image.end(), {230, 210, 40});
  for (int i = 0; i < 1000; ++i) image.insert(image.end(), {60, 60, 60});
  EXPECT_TRUE(light_balance(image).gain.isApproxToConstant(1.0f));
  EXPECT_TRUE(light_balance({}).gain.isApproxToConstant(1.0f));
  // A magenta "light" is no light either (neither warm nor cool).
  std::vector<std::uint8_t> magenta;
  for (int i = 0; i < 100; ++i) magenta.insert(magenta.end(), {240, 180, 230});
  EXPECT_TRUE(light_balance(magenta).gain.isApproxToConstant(1.0f));
}

TEST(ColourNames, MajorityVoteNotMean) {
  // Mostly red with a white logo and a blue rim: the mean would be a pinkish grey.
  Eigen::Matrix<std::uint8_t, 3, Eigen::Dynamic> rgb(3, 10);
  for (int i = 0; i < 10; ++i) rgb.col(i) << 200, 20, 20;
  rgb.col(0) << 255, 255, 255;
  rgb.col(1) << 255, 255, 255;
  rgb.col(2) << 255, 255, 255;
  rgb.col(3) << 20, 20, 220;
  EXPECT_EQ(dominant_colour(rgb), "red");
  EXPECT_EQ(dominant_colour(Eigen::Matrix<std::uint8_t, 3, Eigen::Dynamic>(3, 0)), "");
  EXPECT_EQ(colour_palette().size(), 11u);
}

std::vector<Eigen::Vector2d> rectangle(const Eigen::Vector2d& c, double lx, double ly, double yaw) {
  const Eigen::Rotation2Dd R(yaw);
  std::vector<Eigen::Vector2d> out;
  for (const auto& s :
       {Eigen::Vector2d(1, 1), Eigen::Vector2d(-1, 1), Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, -1)})
    out.push_back(c + R * Eigen::Vector2d(s.x() * lx / 2, s.y() * ly / 2));
  return out;
}

TEST(MinAreaRect, RotatedRectangles) {
  for (const double yaw : {0.0, 0.3, -0.7, 1.2, 1.5707963267948966, 2.5}) {
    const OrientedRect r = min_area_rect(rectangle({3.0, -2.0}, 0.3, 0.1, yaw));
    EXPECT_NEAR(r.center.x(), 3.0, 1e-5);
    EXPECT_NEAR(r.center.y(), -2.0, 1e-5);
    EXPECT_NEAR(r.size.x(), 0.3, 1e-5);
    EXPECT_NEAR(r.size.y(), 0.1, 1e-5);
    EXPECT_GT(r.yaw, -std::numbers::pi / 2);
    EXPECT_LE(r.yaw, std::numbers::pi / 2);
    // The same axis up to its sign.
    const double d = std::fmod(std::abs(r.yaw - yaw), std::numbers::pi);
    EXPECT_LT(std::min(d, std::numbers::pi - d), 1e-4) << yaw;
  }
  // The shorter side given first: x is still the longer one, its yaw a quarter turn on.
  const OrientedRect r = min_area_rect(rectangle({0, 0}, 0.1, 0.4, 0.2));
  EXPECT_NEAR(r.size.x(), 0.4, 1e-5);
  EXPECT_NEAR(r.yaw, 0.2 + std::numbers::pi / 2 - std::numbers::pi, 1e-4);
}

TEST(MinAreaRect, DegenerateInput) {
  EXPECT_EQ(min_area_rect({}).size, Eigen::Vector2d::Zero());
  const OrientedRect one = min_area_rect({{0.5, 0.25}});
  EXPECT_NEAR(one.center.x(), 0.5, 1e-6);
  EXPECT_NEAR(one.size.norm(), 0.0, 1e-6);
  const OrientedRect segment = min_area_rect({{0, 0}, {0.2, 0.2}});
  EXPECT_NEAR(segment.size.x(), 0.2 * std::sqrt(2.0), 1e-5);
  EXPECT_NEAR(segment.size.y(), 0.0, 1e-6);
  EXPECT_NEAR(segment.yaw, std::numbers::pi / 4, 1e-4);
}

}  // namespace
}  // namespace gopla::detectors
