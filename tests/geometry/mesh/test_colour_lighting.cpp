// Colour naming (gopla/geometry/colour_names.hpp) on rendered desks under
// varied light: objects painted with the generator's palette colours (a
// little varied, as the asset sampler varies them), lit by warm to cool
// light, at full to half exposure, from the camera or from the side, with and
// without specular highlights, with and without a white wall behind. Each
// object's pixels (its instance mask) must be named with the colour it was
// painted. Printed per light, with and without the light's balance that the
// detectors use (light_balance); docs/results.md records the figures and the
// candidates measured here and not adopted (CIELAB nearest named colour,
// full white-patch balances). Generated scenes only, never real frames. The
// floors guard what was measured: 335 of 432 (77.5 %) without the balance,
// 347 (80.3 %) with it, and neutral headlight 93 % or more.
#include <cmath>
#include <cstdio>
#include <map>
#include <random>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include "gopla/geometry/colour_names.hpp"
#include "gopla/geometry/layout.hpp"
#include "gopla/geometry/procedural.hpp"
#include "gopla/geometry/render.hpp"

namespace gopla::geometry {
namespace {

CameraIntrinsics kinect() {
  CameraIntrinsics c;
  c.fx = c.fy = 525.0;
  c.cx = 319.5;
  c.cy = 239.5;
  c.width = 640;
  c.height = 480;
  return c;
}

// The camera at `eye` looking at `target`, z up in the world (camera: x right, y down, z forward).
Eigen::Isometry3d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = eye;
  return T;
}

struct Light {
  const char* name;
  Eigen::Vector3f illuminant;
};

// Approximate sRGB white points of black-body light, normalised to the largest channel.
const Light kLights[] = {{"2700K", {1.0f, 0.80f, 0.56f}},
                         {"4000K", {1.0f, 0.91f, 0.80f}},
                         {"5500K", {1.0f, 1.0f, 1.0f}},
                         {"8000K", {0.86f, 0.92f, 1.0f}}};

struct Tally {
  int right = 0, objects = 0;
};

TEST(ColourLighting, PaintedObjectsKeepTheirNamesUnderVariedLight) {
  const std::vector<std::string>& palette = colour_palette();
  const char* categories[] = {"box", "mug", "bowl", "can", "bottle", "book", "cereal box", "tin", "vase"};
  const Rgb tables[] = {Rgb(190, 150, 100), Rgb(230, 230, 225), Rgb(128, 128, 128), Rgb(110, 75, 45)};
  std::mt19937 rng(7);  // the scenes are fixed: the same figures every run
  std::uniform_real_distribution<float> jitter(0.92f, 1.08f), unit(0.0f, 1.0f);

  Tally total, total_balanced;
  std::map<std::string, Tally> by_condition, by_condition_balanced;
  int scene = 0;
  for (const Light& light : kLights) {
    for (const float exposure : {1.0f, 0.75f, 0.5f}) {
      for (const bool side_light : {false, true}) {
        for (const bool wall : {false, true}) {
          Renderer renderer;
          Mesh table = make_box_mesh({1.6f, 1.2f, 0.04f});
          table.rgb = tables[static_cast<std::size_t>(scene) % std::size(tables)];
          renderer.add_instance(renderer.add_asset(table),
                                Eigen::Isometry3d(Eigen::Translation3d(0, 0, -0.02)), 1, "table");
          if (wall) {
            Mesh w = make_box_mesh({3.0f, 0.05f, 2.0f});
            w.rgb = Rgb(232, 232, 226);
            renderer.add_instance(renderer.add_asset(w), Eigen::Isometry3d(Eigen::Translation3d(0, 0.9, 0.5)),
                                  2, "wall");
          }
          std::map<int, std::string> painted;
          for (int k = 0; k < 9; ++k) {
            const std::string& name = palette[rng() % palette.size()];
            Eigen::Vector3f c = colour_by_name(name)->cast<float>();
            const float j = jitter(rng);  // brightness, then a little hue shift
            for (int ch = 0; ch < 3; ++ch) c[ch] = std::clamp(c[ch] * j * jitter(rng), 0.0f, 255.0f);
            const Mesh mesh = make_procedural_mesh(categories[k], static_cast<std::uint64_t>(scene * 10 + k));
            const Eigen::Isometry3d pose =
                Eigen::Translation3d(-0.36 + 0.36 * (k % 3), -0.3 + 0.3 * (k / 3), 0) *
                Eigen::AngleAxisd(6.28 * unit(rng), Eigen::Vector3d::UnitZ());
            const int id = 10 + k;
            renderer.add_instance(renderer.add_asset(mesh), pose, static_cast<std::uint16_t>(id),
                                  categories[k], c.cast<std::uint8_t>());
            painted[id] = name;
          }
          RenderOptions options;
          options.ambient = 0.3f * exposure;
          options.diffuse = 0.7f * exposure;
          options.illuminant = light.illuminant;
          if (side_light) {
            options.light_direction = Eigen::Vector3f(0.6f, -0.7f, -0.4f);  // up and to the right
            options.specular = 0.35f;
          }
          const Frame frame = renderer.render(kinect(), look_at({0, -1.1, 0.9}, {0, 0, 0}), options);
          std::map<int, std::vector<std::size_t>> pixels;
          for (std::size_t p = 0; p < frame.instances.data.size(); ++p)
            if (frame.instances.data[p] >= 10) pixels[frame.instances.data[p]].push_back(p);
          const std::string condition =
              std::string(light.name) + (side_light ? " side+specular" : " headlight");
          const double white = white_level(frame.rgb.data);
          const LightBalance light_of_frame = light_balance(frame.rgb.data);
          for (const auto& [id, list] : pixels) {
            if (list.size() < 50) continue;  // hidden behind another object
            Eigen::Matrix<std::uint8_t, 3, Eigen::Dynamic> rgb(3, static_cast<Eigen::Index>(list.size()));
            for (std::size_t k = 0; k < list.size(); ++k)
              for (int c = 0; c < 3; ++c)
                rgb(c, static_cast<Eigen::Index>(k)) =
                    frame.rgb.data[3 * list[k] + static_cast<std::size_t>(c)];
            const bool right = dominant_colour(rgb, white) == painted.at(id);
            for (Tally* t : {&total, &by_condition[condition]}) {
              t->right += right ? 1 : 0;
              ++t->objects;
            }
            const bool balanced = dominant_colour(rgb, white, light_of_frame) == painted.at(id);
            for (Tally* t : {&total_balanced, &by_condition_balanced[condition]}) {
              t->right += balanced ? 1 : 0;
              ++t->objects;
            }
          }
          ++scene;
        }
      }
    }
  }
  std::printf("colour names under varied light: %d / %d = %.1f %% |", total.right, total.objects,
              100.0 * total.right / total.objects);
  for (const auto& [condition, c] : by_condition)
    std::printf(" %s %.0f", condition.c_str(), 100.0 * c.right / c.objects);
  std::printf("\n");
  std::printf("after the light's balance: %d / %d = %.1f %% |", total_balanced.right, total_balanced.objects,
              100.0 * total_balanced.right / total_balanced.objects);
  for (const auto& [condition, c] : by_condition_balanced)
    std::printf(" %s %.0f", condition.c_str(), 100.0 * c.right / c.objects);
  std::printf("\n");
  ASSERT_GT(total.objects, 300);
  EXPECT_GE(100.0 * total.right / total.objects, 75.0);
  EXPECT_GE(total_balanced.right, total.right);  // the balance earns its place
  EXPECT_GE(100.0 * total_balanced.right / total_balanced.objects, 79.0);
  const Tally& neutral = by_condition_balanced["5500K headlight"];
  EXPECT_GE(100.0 * neutral.right / neutral.objects, 90.0);
}

}  // namespace
}  // namespace gopla::geometry
