// Stationery and media: book, notebook, pen, pencil, dvd box, cd case, glasses case.
#include <cmath>

#include "mesh/procedural_shapes.hpp"

namespace gopla::geometry::detail {
namespace {

const Colour kPages = rgb(242, 238, 225);

Colour cover(RandomDraw& d) {
  return vary(d, pick(d, {rgb(150, 30, 30), rgb(30, 60, 120), rgb(40, 100, 60), rgb(30, 30, 30),
                          rgb(200, 160, 60), rgb(230, 230, 225), rgb(120, 70, 40)}));
}

// Covers and a spine (on the -x side) around a block of pages.
Mesh bound_pages(float w, float l, float t, float board, const Colour& colour) {
  const float inset = 0.003f;
  return combine({painted(box(Vec3(-0.5f * w, -0.5f * l, 0), Vec3(0.5f * w, 0.5f * l, board)), colour),
                  painted(box(Vec3(-0.5f * w, -0.5f * l, t - board), Vec3(0.5f * w, 0.5f * l, t)), colour),
                  painted(box(Vec3(-0.5f * w, -0.5f * l, 0), Vec3(-0.5f * w + board, 0.5f * l, t)), colour),
                  painted(box(Vec3(-0.5f * w + board, -0.5f * l + inset, board),
                              Vec3(0.5f * w - inset, 0.5f * l - inset, t - board)),
                          kPages)});
}

Mesh book(RandomDraw& d, const SizeRange&) {
  const float w = d.uniformf(0.13f, 0.24f);
  const float l = d.uniformf(std::max(0.19f, 1.2f * w), std::min(0.31f, 1.6f * w));
  return bound_pages(w, l, d.uniformf(0.012f, 0.065f), d.uniformf(0.002f, 0.003f), cover(d));
}

Mesh notebook(RandomDraw& d, const SizeRange&) {
  const float w = d.uniformf(0.105f, 0.215f);
  const float l = d.uniformf(std::max(0.155f, 1.3f * w), std::min(0.29f, 1.5f * w));
  return bound_pages(w, l, d.uniformf(0.006f, 0.018f), 0.0008f, cover(d));
}

// Lathe along z, then laid along +y (rot_x(-90°) takes z to y and y to -z).
Mesh lay_along_y(Mesh m) {
  return std::move(rotate(m, rot_x(-0.5f * kPi)));
}

Mesh pen(RandomDraw& d, const SizeRange&) {
  const float r = 0.5f * d.uniformf(0.0095f, 0.0125f);
  const float l = d.uniformf(0.133f, 0.147f);
  const Colour colour = pick(d, {rgb(20, 40, 150), rgb(20, 20, 20), rgb(180, 20, 20), rgb(230, 230, 230)});
  const Colour cap_colour = vary(d, colour, 20);
  Mesh body = lathe({Vec2(0, 0), Vec2(0.0006f, 0), Vec2(0.0015f, 0.003f), Vec2(0.8f * r, 0.016f),
                     Vec2(r, 0.02f), Vec2(r, l - 0.004f), Vec2(0.7f * r, l), Vec2(0, l)},
                    20);
  const float cap_r = r + 0.0006f, cap_from = l - d.uniformf(0.045f, 0.06f);
  Mesh cap = bevelled_cylinder(cap_r, cap_from, l + 0.001f, 0.0012f, 20);
  // The clip on top (local -y becomes +z once laid down).
  Mesh clip = box(Vec3(-0.0012f, -cap_r - 0.0014f, l - 0.04f), Vec3(0.0012f, -cap_r + 0.0004f, l - 0.002f));
  return lay_along_y(combine({painted(std::move(body), colour), painted(std::move(cap), cap_colour),
                              painted(std::move(clip), cap_colour)}));
}

Mesh pencil(RandomDraw& d, const SizeRange&) {
  const float r = d.uniformf(0.00415f, 0.0044f);  // across corners / 2; flats at r cos 30°
  const float l = d.uniformf(0.155f, 0.188f);
  const float cone = d.uniformf(0.015f, 0.02f);
  const bool eraser = d.chance(0.7);
  const float end = eraser ? l - 0.012f : l;
  std::vector<Mesh> parts{
      painted(lathe({Vec2(0, 0), Vec2(0.0004f, 0.0002f), Vec2(0.0009f, 0.003f), Vec2(0, 0.003f)}, 6),
              rgb(50, 50, 55)),
      painted(lathe({Vec2(0, 0.0025f), Vec2(0.0009f, 0.0025f), Vec2(r, cone), Vec2(0, cone)}, 6),
              rgb(225, 190, 140)),
      painted(lathe({Vec2(0, cone - 0.0005f), Vec2(r, cone - 0.0005f), Vec2(r, end), Vec2(0, end)}, 6),
              vary(d, pick(d, {rgb(240, 200, 30), rgb(30, 100, 50), rgb(180, 30, 30), rgb(30, 30, 30)}), 8))};
  if (eraser) {
    parts.push_back(painted(cylinder(0.0037f, end - 0.0005f, end + 0.006f, 12), rgb(190, 190, 185)));
    parts.push_back(painted(bevelled_cylinder(0.0034f, end + 0.0055f, l, 0.001f, 12), rgb(235, 140, 150)));
  }
  return lay_along_y(combine(std::move(parts)));
}

Mesh dvd_box(RandomDraw& d, const SizeRange&) {
  const Vec3 size(d.uniformf(0.134f, 0.137f), d.uniformf(0.014f, 0.0155f), d.uniformf(0.19f, 0.193f));
  return painted(
      box(Vec3(-0.5f * size.x(), -0.5f * size.y(), 0), Vec3(0.5f * size.x(), 0.5f * size.y(), size.z())),
      cover(d));
}

Mesh cd_case(RandomDraw& d, const SizeRange&) {
  const Vec3 size(d.uniformf(0.14f, 0.143f), d.uniformf(0.0102f, 0.0106f), d.uniformf(0.1235f, 0.1245f));
  return combine({painted(box(Vec3(-0.5f * size.x(), -0.5f * size.y(), 0),
                              Vec3(0.5f * size.x(), 0.5f * size.y(), size.z())),
                          rgb(200, 210, 215)),
                  painted(box(Vec3(-0.5f * size.x() + 0.006f, -0.5f * size.y() - 0.0003f, 0.003f),
                              Vec3(0.5f * size.x() - 0.003f, -0.5f * size.y() + 0.001f, size.z() - 0.003f)),
                          cover(d))});
}

Mesh glasses_case(RandomDraw& d, const SizeRange&) {
  const float l = d.uniformf(0.145f, 0.168f), w = d.uniformf(0.052f, 0.068f), h = d.uniformf(0.032f, 0.044f);
  // A rounded-off capsule (superellipse profile), long along x.
  std::vector<Vec2> profile;
  const int steps = 24;
  for (int i = 0; i <= steps; ++i) {
    const float t = -1.0f + 2.0f * static_cast<float>(i) / static_cast<float>(steps);
    const float r = (i == 0 || i == steps) ? 0.0f : std::pow(1.0f - std::pow(std::abs(t), 3.5f), 1.0f / 3.5f);
    profile.emplace_back(r, t);
  }
  Mesh m = lathe(profile, 32);
  rotate(m, rot_y(0.5f * kPi));  // axis z -> x
  scale(m, Vec3(0.5f * l, 0.5f * w, 0.5f * h));
  return painted(std::move(m),
                 vary(d, pick(d, {rgb(30, 30, 30), rgb(120, 70, 40), rgb(40, 60, 110), rgb(160, 30, 40)})));
}

}  // namespace

void add_stationery(std::vector<CategoryBuilder>& table) {
  table.push_back({{"book", size_range(0.12f, 0.18f, 0.01f, 0.25f, 0.32f, 0.07f)}, book});
  table.push_back({{"notebook", size_range(0.10f, 0.15f, 0.005f, 0.22f, 0.30f, 0.02f)}, notebook});
  table.push_back({{"pen", size_range(0.009f, 0.13f, 0.009f, 0.016f, 0.15f, 0.016f)}, pen});
  table.push_back({{"pencil", size_range(0.007f, 0.15f, 0.007f, 0.009f, 0.19f, 0.009f)}, pencil});
  table.push_back({{"dvd box", size_range(0.13f, 0.014f, 0.19f, 0.14f, 0.02f, 0.20f)}, dvd_box});
  table.push_back({{"cd case", size_range(0.12f, 0.01f, 0.12f, 0.145f, 0.012f, 0.125f)}, cd_case});
  table.push_back({{"glasses case", size_range(0.14f, 0.05f, 0.03f, 0.17f, 0.07f, 0.045f)}, glasses_case});
}

}  // namespace gopla::geometry::detail
