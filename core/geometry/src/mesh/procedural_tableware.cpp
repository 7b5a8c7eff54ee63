// Tableware: mug, cup, teacup, glass, wine glass, bowl, plate, saucer, soap dish.
// Vessels have a wall and a floor (closed solids, open at the top).
#include <cmath>

#include "mesh/procedural_shapes.hpp"

namespace gopla::geometry::detail {
namespace {

constexpr int kSegments = 48;

Colour ceramic(RandomDraw& d) {
  return vary(d, pick(d, {rgb(240, 240, 235), rgb(250, 250, 250), rgb(30, 60, 140), rgb(180, 30, 35),
                          rgb(40, 40, 45), rgb(230, 200, 60), rgb(60, 140, 80), rgb(120, 170, 210)}));
}

// A D-shaped handle on the wall of radius `wall_r` (outer), reaching `reach`
// beyond it, centred at height zc, its ends sunk into the wall.
Mesh handle(float wall_r, float wall, float reach, float zc, float half_height, float tube_r) {
  const float ax = reach - tube_r;
  const float az = half_height - tube_r;
  std::vector<Vec3> path{Vec3(wall_r - 0.6f * wall, 0, zc + az)};
  const int steps = 24;
  for (int i = 0; i <= steps; ++i) {
    const float a = 0.5f * kPi - kPi * static_cast<float>(i) / static_cast<float>(steps);
    path.emplace_back(wall_r + ax * std::cos(a), 0, zc + az * std::sin(a));
  }
  path.emplace_back(wall_r - 0.6f * wall, 0, zc - az);
  return tube(path, tube_r, 16);
}

Mesh mug(RandomDraw& d, const SizeRange&) {
  const float r = 0.5f * d.uniformf(0.08f, 0.097f);
  const float h = d.uniformf(0.082f, 0.115f);
  const float wall = d.uniformf(0.0045f, 0.006f);
  const float reach = d.uniformf(0.022f, 0.032f);
  const float bevel = 0.003f;
  Mesh body =
      vessel({Vec2(r - bevel, 0), Vec2(r, bevel), Vec2(r, h)}, wall, d.uniformf(0.007f, 0.01f), kSegments);
  const float tube_r = d.uniformf(0.005f, 0.0065f);
  const float half_height = std::min(0.36f * h, 1.3f * reach);
  Mesh grip = handle(r, wall, reach, 0.55f * h, half_height, tube_r);
  const Colour colour = ceramic(d);
  return combine({painted(std::move(body), colour), painted(std::move(grip), colour)});
}

Mesh cup(RandomDraw& d, const SizeRange&) {
  const float top = 0.5f * d.uniformf(0.072f, 0.095f);
  const float bottom = top * d.uniformf(0.65f, 0.8f);
  const float h = d.uniformf(0.075f, 0.115f);
  Mesh m = vessel({Vec2(bottom, 0), Vec2(0.5f * (top + bottom), 0.5f * h), Vec2(top, h)},
                  d.uniformf(0.0022f, 0.003f), 0.004f, kSegments);
  return painted(std::move(m), vary(d, pick(d, {rgb(245, 245, 240), rgb(200, 60, 50), rgb(90, 140, 200),
                                                rgb(230, 210, 170), rgb(60, 60, 60)})));
}

Mesh teacup(RandomDraw& d, const SizeRange&) {
  const float r = 0.5f * d.uniformf(0.082f, 0.098f);
  const float h = d.uniformf(0.052f, 0.075f);
  const float foot = 0.45f * r, foot_h = 0.006f;
  std::vector<Vec2> outer{Vec2(foot, 0)};
  for (const Vec2& p : curve(
           [&](float s) {
             const float a = 0.5f * kPi * s;
             return Vec2(foot + (r - foot) * std::pow(std::sin(a), 0.8f), foot_h + (h - foot_h) * s);
           },
           12)) {
    outer.push_back(p);
  }
  const float wall = d.uniformf(0.003f, 0.004f);
  Mesh body = vessel(outer, wall, foot_h + 0.004f, kSegments);
  const float reach = d.uniformf(0.015f, 0.021f);
  // The wall is at radius ~r near the top, where the handle attaches.
  const float zc = 0.62f * h;
  const float wall_r =
      foot + (r - foot) * std::pow(std::sin(0.5f * kPi * (zc - foot_h) / (h - foot_h)), 0.8f);
  Mesh grip = handle(wall_r, wall, reach + (r - wall_r), zc, std::min(0.28f * h, 0.016f), 0.0035f);
  const Colour colour = ceramic(d);
  return combine({painted(std::move(body), colour), painted(std::move(grip), colour)});
}

Mesh glass(RandomDraw& d, const SizeRange&) {
  const float top = 0.5f * d.uniformf(0.062f, 0.088f);
  const float bottom = top * d.uniformf(0.82f, 1.0f);
  const float h = d.uniformf(0.085f, 0.155f);
  Mesh m = vessel({Vec2(bottom, 0), Vec2(top, h)}, 0.0025f, d.uniformf(0.006f, 0.012f), kSegments);
  return painted(std::move(m), vary(d, rgb(205, 220, 230), 8));
}

Mesh wine_glass(RandomDraw& d, const SizeRange&) {
  const float r = 0.5f * d.uniformf(0.072f, 0.096f);
  const float foot = r * d.uniformf(0.8f, 0.95f);
  const float stem = 0.0035f;
  const float stem_h = d.uniformf(0.065f, 0.1f);
  const float bowl_h = d.uniformf(0.08f, 0.11f);
  const float zb = 0.004f + stem_h;
  std::vector<Vec2> outer{Vec2(foot, 0), Vec2(foot, 0.0025f), Vec2(2 * stem, 0.008f), Vec2(stem, 0.014f),
                          Vec2(stem, zb)};
  // Tulip: widest at 60 % of the bowl, slightly narrower at the rim.
  const float widest = r / 0.96f;
  for (const Vec2& p : curve(
           [&](float s) {
             const float a = std::min(s / 0.6f, 1.0f);
             const float swell = std::sqrt(1.0f - (1.0f - a) * (1.0f - a));
             const float narrow = s > 0.6f ? 0.04f * (s - 0.6f) / 0.4f : 0.0f;
             return Vec2(stem + (widest - stem) * swell * (1.0f - narrow), zb + bowl_h * s);
           },
           16)) {
    if (p.y() > zb) outer.push_back(p);
  }
  Mesh m = vessel(outer, 0.0018f, zb + 0.006f, kSegments);
  return painted(std::move(m), vary(d, rgb(210, 222, 232), 6));
}

Mesh bowl(RandomDraw& d, const SizeRange&) {
  const float r = 0.5f * d.uniformf(0.125f, 0.21f);
  const float h = std::clamp(2 * r * d.uniformf(0.38f, 0.5f), 0.052f, 0.098f);
  const float foot = r * d.uniformf(0.33f, 0.42f), foot_h = 0.006f;
  std::vector<Vec2> outer{Vec2(foot, 0)};
  for (const Vec2& p : curve(
           [&](float s) {
             const float a = 0.5f * kPi * s;
             return Vec2(foot + (r - foot) * std::sin(a), foot_h + (h - foot_h) * (1.0f - std::cos(a)));
           },
           16)) {
    outer.push_back(p);
  }
  const float wall = d.uniformf(0.0035f, 0.005f);
  return painted(vessel(outer, wall, foot_h + wall, kSegments), ceramic(d));
}

// Plates and saucers: a foot ring, a shallow well, a raised rim.
Mesh flat_dish(RandomDraw& d, float r, float h, float wall) {
  const float foot = r * d.uniformf(0.33f, 0.4f), foot_h = 0.003f;
  const float well = r * d.uniformf(0.55f, 0.68f);
  std::vector<Vec2> outer{Vec2(foot, 0), Vec2(foot, foot_h), Vec2(well, foot_h + 0.35f * (h - foot_h - wall)),
                          Vec2(0.5f * (well + r), foot_h + 0.75f * (h - foot_h)), Vec2(r, h)};
  return vessel(outer, wall, foot_h + wall, 64);
}

Mesh plate(RandomDraw& d, const SizeRange&) {
  return painted(
      flat_dish(d, 0.5f * d.uniformf(0.19f, 0.29f), d.uniformf(0.018f, 0.03f), d.uniformf(0.0035f, 0.0045f)),
      ceramic(d));
}

Mesh saucer(RandomDraw& d, const SizeRange&) {
  return painted(flat_dish(d, 0.5f * d.uniformf(0.125f, 0.165f), d.uniformf(0.013f, 0.022f), 0.003f),
                 ceramic(d));
}

Mesh soap_dish(RandomDraw& d, const SizeRange&) {
  const float sx = d.uniformf(0.095f, 0.115f), sy = d.uniformf(0.125f, 0.145f),
              h = d.uniformf(0.022f, 0.036f);
  const float r = 0.25f * (sx + sy);
  Mesh m = vessel({Vec2(0.8f * r, 0), Vec2(0.97f * r, 0.6f * h), Vec2(r, h)}, 0.003f, 0.004f, kSegments);
  scale(m, Vec3(0.5f * sx / r, 0.5f * sy / r, 1.0f));
  return painted(std::move(m),
                 vary(d, pick(d, {rgb(245, 245, 245), rgb(170, 210, 200), rgb(200, 180, 150)})));
}

}  // namespace

void add_tableware(std::vector<CategoryBuilder>& table) {
  table.push_back({{"mug", size_range(0.10f, 0.08f, 0.08f, 0.13f, 0.10f, 0.12f)}, mug});
  table.push_back({{"cup", size_range(0.07f, 0.07f, 0.07f, 0.10f, 0.10f, 0.12f)}, cup});
  table.push_back({{"teacup", size_range(0.09f, 0.08f, 0.05f, 0.12f, 0.10f, 0.08f)}, teacup});
  table.push_back({{"glass", size_range(0.06f, 0.06f, 0.08f, 0.09f, 0.09f, 0.16f)}, glass});
  table.push_back({{"wine glass", size_range(0.07f, 0.07f, 0.15f, 0.10f, 0.10f, 0.24f)}, wine_glass});
  table.push_back({{"bowl", size_range(0.12f, 0.12f, 0.05f, 0.22f, 0.22f, 0.10f)}, bowl});
  table.push_back({{"plate", size_range(0.18f, 0.18f, 0.015f, 0.30f, 0.30f, 0.035f)}, plate});
  table.push_back({{"saucer", size_range(0.12f, 0.12f, 0.01f, 0.17f, 0.17f, 0.025f)}, saucer});
  table.push_back({{"soap dish", size_range(0.09f, 0.12f, 0.02f, 0.12f, 0.15f, 0.04f)}, soap_dish});
}

}  // namespace gopla::geometry::detail
