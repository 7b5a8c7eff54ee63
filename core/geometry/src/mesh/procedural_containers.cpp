// Containers: bottle, can, jar, tin, canister, cereal box, box, milk carton, tissue box.
// Closed containers are solids (their inside is never seen).
#include <cmath>

#include "mesh/procedural_shapes.hpp"

namespace gopla::geometry::detail {
namespace {

constexpr int kSegments = 40;

Colour bright(RandomDraw& d) {
  return vary(d, pick(d, {rgb(200, 30, 40), rgb(240, 190, 40), rgb(30, 90, 170), rgb(40, 150, 70),
                          rgb(240, 120, 30), rgb(120, 50, 140), rgb(235, 235, 230), rgb(30, 30, 35)}));
}

Mesh bottle(RandomDraw& d, const SizeRange&) {
  const float r = 0.5f * d.uniformf(0.062f, 0.09f);
  const float h = d.uniformf(0.17f, 0.31f);
  const float neck_r = d.uniformf(0.011f, 0.016f);
  const float cap_r = neck_r + 0.0015f;
  const float cap_h = d.uniformf(0.012f, 0.02f);
  const float neck_h = d.uniformf(0.02f, 0.045f);
  const float shoulder_h = h * d.uniformf(0.15f, 0.28f);
  const float body_top = h - cap_h - neck_h - shoulder_h;
  const float neck_top = h - cap_h + 0.004f;
  std::vector<Vec2> profile{Vec2(0, 0), Vec2(r - 0.004f, 0), Vec2(r, 0.004f), Vec2(r, body_top)};
  for (const Vec2& p : curve(
           [&](float s) {
             return Vec2(neck_r + (r - neck_r) * 0.5f * (1 + std::cos(kPi * s)), body_top + shoulder_h * s);
           },
           12)) {
    if (p.y() > body_top) profile.push_back(p);
  }
  profile.emplace_back(neck_r, neck_top);
  profile.emplace_back(0, neck_top);
  const Colour glass = pick(d, {rgb(190, 215, 230), rgb(40, 110, 60), rgb(110, 60, 30), rgb(220, 225, 230)});
  return combine({painted(lathe(profile, kSegments), vary(d, glass, 8)),
                  painted(bevelled_cylinder(cap_r, h - cap_h, h, 0.001f, kSegments), bright(d))});
}

Mesh can(RandomDraw& d, const SizeRange&) {
  // Soda cans (6.6 x 12.2 cm), food tins, tall crisp tubes.
  const int kind = d.integer(0, 2);
  const float r = 0.5f * (kind == 0 ? d.uniformf(0.064f, 0.068f) : d.uniformf(0.07f, 0.085f));
  const float h = kind == 0   ? d.uniformf(0.115f, 0.125f)
                  : kind == 1 ? d.uniformf(0.095f, 0.125f)
                              : d.uniformf(0.18f, 0.24f);
  const std::vector<Vec2> profile{Vec2(0, 0.002f),   Vec2(0.8f * r, 0.002f),      Vec2(0.85f * r, 0),
                                  Vec2(r, 0.008f),   Vec2(r, h - 0.008f),         Vec2(0.94f * r, h),
                                  Vec2(0.9f * r, h), Vec2(0.88f * r, h - 0.003f), Vec2(0, h - 0.003f)};
  return painted(lathe(profile, kSegments), bright(d));
}

Mesh jar(RandomDraw& d, const SizeRange&) {
  const float r = 0.5f * d.uniformf(0.065f, 0.11f);
  const float h = d.uniformf(0.085f, 0.17f);
  const float lid_h = d.uniformf(0.015f, 0.025f);
  const float neck_r = 0.86f * r, shoulder = 0.12f * h;
  const float body_top = h - lid_h - shoulder;
  std::vector<Vec2> profile{Vec2(0, 0), Vec2(r - 0.005f, 0), Vec2(r, 0.005f), Vec2(r, body_top)};
  for (const Vec2& p : curve(
           [&](float s) {
             return Vec2(neck_r + (r - neck_r) * std::cos(0.5f * kPi * s), body_top + shoulder * s);
           },
           6)) {
    if (p.y() > body_top) profile.push_back(p);
  }
  profile.emplace_back(neck_r, h - lid_h + 0.003f);
  profile.emplace_back(0, h - lid_h + 0.003f);
  return combine({painted(lathe(profile, kSegments), vary(d, rgb(200, 215, 220), 10)),
                  painted(bevelled_cylinder(neck_r + 0.002f, h - lid_h, h, 0.002f, kSegments), bright(d))});
}

Mesh tin(RandomDraw& d, const SizeRange&) {
  const float r = 0.5f * d.uniformf(0.13f, 0.24f);
  const float h = d.uniformf(0.045f, 0.095f);
  const float lid_h = std::min(0.3f * h, 0.02f);
  const Colour colour = pick(d, {rgb(30, 60, 150), rgb(180, 30, 40), rgb(200, 200, 205), rgb(40, 110, 60)});
  return combine({painted(cylinder(r - 0.002f, 0, h - lid_h + 0.002f, 64), colour),
                  painted(bevelled_cylinder(r, h - lid_h, h, 0.003f, 64), vary(d, colour, 10))});
}

Mesh canister(RandomDraw& d, const SizeRange&) {
  const float r = 0.5f * d.uniformf(0.065f, 0.125f);
  const float h = d.uniformf(0.11f, 0.23f);
  const float lid_h = d.uniformf(0.02f, 0.035f);
  const float knob_h = d.chance(0.5) ? 0.012f : 0.0f;
  const Colour colour = pick(d, {rgb(235, 235, 230), rgb(190, 190, 195), rgb(160, 40, 40), rgb(40, 40, 40)});
  std::vector<Mesh> parts{
      painted(cylinder(r - 0.002f, 0, h - knob_h - lid_h + 0.002f, kSegments), colour),
      painted(bevelled_cylinder(r, h - knob_h - lid_h, h - knob_h, 0.003f, kSegments), colour)};
  if (knob_h > 0)
    parts.push_back(painted(bevelled_cylinder(0.012f, h - knob_h - 0.002f, h, 0.003f, 16), rgb(60, 60, 60)));
  return combine(std::move(parts));
}

Mesh cereal_box(RandomDraw& d, const SizeRange&) {
  const Vec3 size(d.uniformf(0.19f, 0.29f), d.uniformf(0.055f, 0.085f), d.uniformf(0.26f, 0.38f));
  return painted(
      box(Vec3(-0.5f * size.x(), -0.5f * size.y(), 0), Vec3(0.5f * size.x(), 0.5f * size.y(), size.z())),
      bright(d));
}

Mesh plain_box(RandomDraw& d, const SizeRange&) {
  const float x = d.uniformf(0.06f, 0.38f);
  const float y = d.uniformf(0.06f, std::min(x, 0.28f));
  const float z = d.uniformf(0.04f, 0.28f);
  const float lid = std::min(0.25f * z, 0.04f), lip = 0.003f;
  const Colour colour = pick(d, {rgb(190, 150, 100), rgb(170, 130, 85), rgb(235, 235, 230), rgb(40, 40, 45)});
  return combine(
      {painted(box(Vec3(-0.5f * x + lip, -0.5f * y + lip, 0),
                   Vec3(0.5f * x - lip, 0.5f * y - lip, z - 0.5f * lid)),
               colour),
       painted(box(Vec3(-0.5f * x, -0.5f * y, z - lid), Vec3(0.5f * x, 0.5f * y, z)), vary(d, colour, 8))});
}

Mesh milk_carton(RandomDraw& d, const SizeRange&) {
  const float a = d.uniformf(0.065f, 0.095f);
  const float body = d.uniformf(0.13f, 0.2f);
  const float gable = a * d.uniformf(0.3f, 0.4f);
  const Colour colour = pick(d, {rgb(240, 240, 235), rgb(230, 200, 80), rgb(90, 150, 210), rgb(220, 90, 60)});
  Mesh roof = prism({Vec2(-0.5f * a, 0), Vec2(0.5f * a, 0), Vec2(0, gable)}, -0.5f * a, 0.5f * a);
  rotate(roof, rot_x(0.5f * kPi));  // the triangle stands in x-z, the ridge runs along y
  translate(roof, Vec3(0, 0, body));
  const float ridge = body + gable;
  return combine(
      {painted(box(Vec3(-0.5f * a, -0.5f * a, 0), Vec3(0.5f * a, 0.5f * a, body + 0.001f)), colour),
       painted(std::move(roof), colour),
       painted(box(Vec3(-0.002f, -0.5f * a, ridge - 0.006f), Vec3(0.002f, 0.5f * a, ridge + 0.008f)),
               colour)});
}

Mesh tissue_box(RandomDraw& d, const SizeRange&) {
  const bool cube = d.chance(0.4);
  const float x = cube ? d.uniformf(0.115f, 0.125f) : d.uniformf(0.21f, 0.24f);
  const float y = cube ? x : d.uniformf(0.115f, 0.125f);
  const float z = cube ? d.uniformf(0.1f, 0.108f) : d.uniformf(0.08f, 0.095f);
  const float puff = d.uniformf(0.008f, 0.018f);
  Mesh tissue = ellipsoid(Vec3(d.uniformf(0.025f, 0.04f), d.uniformf(0.015f, 0.025f), puff + 0.004f), 16);
  translate(tissue, Vec3(0, 0, z - 0.004f));
  return combine({painted(box(Vec3(-0.5f * x, -0.5f * y, 0), Vec3(0.5f * x, 0.5f * y, z)), bright(d)),
                  painted(std::move(tissue), rgb(248, 248, 248))});
}

}  // namespace

void add_containers(std::vector<CategoryBuilder>& table) {
  table.push_back({{"bottle", size_range(0.06f, 0.06f, 0.15f, 0.10f, 0.10f, 0.32f)}, bottle});
  table.push_back({{"can", size_range(0.05f, 0.05f, 0.09f, 0.09f, 0.09f, 0.25f)}, can});
  table.push_back({{"jar", size_range(0.06f, 0.06f, 0.08f, 0.12f, 0.12f, 0.18f)}, jar});
  table.push_back({{"tin", size_range(0.12f, 0.12f, 0.04f, 0.25f, 0.25f, 0.10f)}, tin});
  table.push_back({{"canister", size_range(0.06f, 0.06f, 0.10f, 0.14f, 0.14f, 0.25f)}, canister});
  table.push_back({{"cereal box", size_range(0.18f, 0.05f, 0.25f, 0.30f, 0.09f, 0.40f)}, cereal_box});
  table.push_back({{"box", size_range(0.05f, 0.05f, 0.03f, 0.40f, 0.30f, 0.30f)}, plain_box});
  table.push_back({{"milk carton", size_range(0.06f, 0.06f, 0.15f, 0.10f, 0.10f, 0.28f)}, milk_carton});
  table.push_back({{"tissue box", size_range(0.11f, 0.11f, 0.08f, 0.25f, 0.13f, 0.13f)}, tissue_box});
}

}  // namespace gopla::geometry::detail
