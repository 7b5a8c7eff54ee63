// Printed surfaces (gopla/geometry/surface_print.hpp): a seed prints the same
// pattern every time, several inks and the base colour over a surface, and the
// renderer prints it in the object's frame, so that it moves with the object.
#include <gtest/gtest.h>

#include <set>
#include <tuple>

#include "gopla/geometry/layout.hpp"
#include "gopla/geometry/procedural.hpp"
#include "gopla/geometry/render.hpp"
#include "gopla/geometry/surface_print.hpp"

namespace gopla::geometry {
namespace {

using Key = std::tuple<int, int, int>;
Key key(const Eigen::Vector3f& c) {
  return {static_cast<int>(c[0]), static_cast<int>(c[1]), static_cast<int>(c[2])};
}

TEST(SurfacePrint, SameSeedSamePatternOverSeveralInksAndTheBase) {
  const Eigen::Vector3f base(200, 30, 30);
  const PrintPattern a = PrintPattern::from({42}), b = PrintPattern::from({42}), c = PrintPattern::from({43});
  std::set<Key> colours;
  int on_base = 0, differs = 0, total = 0;
  for (float x = 0; x < 0.3f; x += 0.004f) {
    for (float z = 0; z < 0.3f; z += 0.004f) {
      const Eigen::Vector3f p(x, -0.05f, z);
      const Eigen::Vector3f ca = a.colour_at(p, base);
      EXPECT_EQ(key(ca), key(b.colour_at(p, base)));
      differs += key(ca) != key(c.colour_at(p, base)) ? 1 : 0;
      on_base += key(ca) == key(base) ? 1 : 0;
      EXPECT_TRUE((ca.array() >= 0).all() && (ca.array() <= 255).all());
      colours.insert(key(ca));
      ++total;
    }
  }
  EXPECT_GE(colours.size(), 3U);  // the base and at least two inks (or an ink and lettering)
  EXPECT_GT(on_base, total / 20);
  EXPECT_LT(on_base, total - total / 20);
  EXPECT_GT(differs, total / 10);  // another seed, another pattern
  EXPECT_GE(a.colours, 2);
  EXPECT_LE(a.colours, 4);
  EXPECT_GT(a.patch, 0.01f);
}

TEST(SurfacePrint, TheRendererPrintsInTheObjectFrame) {
  const CameraIntrinsics cam = LayoutCamera{}.intrinsics;  // the Kinect-class default, 640x480, f 525
  const Mesh box = make_box_mesh(Eigen::Vector3f(0.3f, 0.3f, 0.3f));
  auto colours_of = [&](const std::optional<SurfacePrint>& print, double shift) {
    Renderer renderer;
    const int asset = renderer.add_asset(box);
    renderer.add_instance(asset, Eigen::Isometry3d(Eigen::Translation3d(shift, 0, 1.5)), 2, "box",
                          Rgb(40, 90, 200), print);
    RenderOptions flat;  // no shading: a colour is the surface's own
    flat.ambient = 1.0f;
    flat.diffuse = 0.0f;
    const Frame f = renderer.render(cam, Eigen::Isometry3d::Identity(), flat);
    std::vector<Key> out;
    for (int v = 200; v < 280; v += 2)
      for (int u = 290; u < 350; u += 2) {
        const int su = u + static_cast<int>(std::lround(cam.fx * shift / 1.35));
        out.push_back({f.rgb.at(su, v, 0), f.rgb.at(su, v, 1), f.rgb.at(su, v, 2)});
      }
    return out;
  };
  const auto plain = colours_of(std::nullopt, 0);
  EXPECT_EQ(std::set<Key>(plain.begin(), plain.end()).size(), 1U);  // one face: one colour
  const auto printed = colours_of(SurfacePrint{7}, 0);
  EXPECT_GE(std::set<Key>(printed.begin(), printed.end()).size(), 2U);
  // Moved by a whole number of pixels at the front face (z = 1.35): the same pattern at the new place.
  const double shift = 40 * 1.35 / 525.0;
  const auto moved = colours_of(SurfacePrint{7}, shift);
  int same = 0;
  for (std::size_t i = 0; i < printed.size(); ++i) same += printed[i] == moved[i] ? 1 : 0;
  EXPECT_GT(same, static_cast<int>(printed.size() * 9 / 10));
}

}  // namespace
}  // namespace gopla::geometry
