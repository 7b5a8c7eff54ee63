// Household objects: spoon, fork, knife, toothbrush, soap, candle, vase, plant pot, orange, pear.
#include <cmath>

#include "mesh/procedural_shapes.hpp"

namespace gopla::geometry::detail {
namespace {

Colour steel(RandomDraw& d) {
  return vary(d, rgb(190, 192, 198), 8);
}

// A cutlery handle from y0 to y1 (widths w0 -> w1, rounded end), `t` thick,
// rising by `tilt` radians from its start.
Mesh handle_bar(float y0, float y1, float w0, float w1, float t, float tilt) {
  std::vector<Vec2> outline{Vec2(-0.5f * w0, y0), Vec2(0.5f * w0, y0)};
  const float end_r = 0.5f * w1;
  for (int i = 0; i <= 8; ++i) {  // rounded end
    const float a = kPi * static_cast<float>(i) / 8.0f;
    outline.emplace_back(end_r * std::cos(a), y1 - end_r + end_r * std::sin(a));
  }
  Mesh m = prism(outline, 0, t);
  translate(m, Vec3(0, -y0, 0));
  rotate(m, rot_x(tilt));
  return std::move(translate(m, Vec3(0, y0, 0)));
}

Mesh spoon(RandomDraw& d, const SizeRange&) {
  const float l = d.uniformf(0.15f, 0.195f);
  const float bw = d.uniformf(0.032f, 0.046f), bl = bw * d.uniformf(1.35f, 1.6f),
              bh = d.uniformf(0.008f, 0.012f);
  Mesh bowl = ellipsoid(Vec3(0.5f * bw, 0.5f * bl, 0.5f * bh), 24);
  translate(bowl, Vec3(0, -0.5f * l + 0.5f * bl, 0.5f * bh));
  const float y0 = -0.5f * l + 0.9f * bl;
  Mesh bar = handle_bar(y0, 0.5f * l, 0.006f, d.uniformf(0.011f, 0.014f), 0.0025f, d.uniformf(0.07f, 0.13f));
  translate(bar, Vec3(0, 0, 0.5f * bh - 0.0015f));
  const Colour colour = steel(d);
  return combine({painted(std::move(bowl), colour), painted(std::move(bar), colour)});
}

Mesh fork(RandomDraw& d, const SizeRange&) {
  const float l = d.uniformf(0.17f, 0.2f);
  const float hw = d.uniformf(0.022f, 0.028f), head_l = d.uniformf(0.022f, 0.03f),
              tine_l = d.uniformf(0.03f, 0.04f);
  const float t = 0.0025f;
  const float head_y0 = -0.5f * l + tine_l;
  std::vector<Mesh> parts{box(Vec3(-0.5f * hw, head_y0 - 0.001f, 0), Vec3(0.5f * hw, head_y0 + head_l, t))};
  const float gap = 0.0025f, tine_w = (hw - 3 * gap) / 4;
  for (int i = 0; i < 4; ++i) {
    const float x0 = -0.5f * hw + static_cast<float>(i) * (tine_w + gap);
    parts.push_back(box(Vec3(x0, -0.5f * l, 0), Vec3(x0 + tine_w, head_y0, t)));
  }
  parts.push_back(handle_bar(head_y0 + head_l - 0.002f, 0.5f * l, 0.007f, d.uniformf(0.011f, 0.014f), t,
                             d.uniformf(0.05f, 0.09f)));
  return painted(combine(std::move(parts)), steel(d));
}

Mesh knife(RandomDraw& d, const SizeRange&) {
  const float l = d.uniformf(0.19f, 0.24f);
  const float blade_l = l * d.uniformf(0.45f, 0.55f), bw = d.uniformf(0.016f, 0.024f);
  const float handle_w = d.uniformf(0.015f, 0.02f), handle_t = d.uniformf(0.009f, 0.014f);
  // Blade: a straight back (+x), the edge curving to the tip at -y.
  const float y_tip = -0.5f * l, y_base = y_tip + blade_l;
  std::vector<Vec2> blade{Vec2(-0.5f * bw, y_base), Vec2(-0.5f * bw, y_tip + 0.4f * blade_l)};
  for (int i = 1; i <= 8; ++i) {
    const float a = 0.5f * kPi * static_cast<float>(i) / 8.0f;
    blade.emplace_back(-0.5f * bw + bw * (1 - std::cos(a)), y_tip + 0.4f * blade_l * (1 - std::sin(a)));
  }
  blade.emplace_back(0.5f * bw, y_base);
  // The outline above runs clockwise: reverse it.
  std::reverse(blade.begin(), blade.end());
  Mesh handle = prism(rounded_rectangle(handle_w, l - blade_l + 0.005f, 0.4f * handle_w, 4), 0, handle_t);
  translate(handle, Vec3(0, y_base + 0.5f * (l - blade_l) - 0.0025f, 0));
  return combine({painted(prism(blade, 0, 0.002f), steel(d)),
                  painted(std::move(handle),
                          vary(d, pick(d, {rgb(30, 30, 30), rgb(110, 70, 40), rgb(190, 192, 198)})))});
}

Mesh toothbrush(RandomDraw& d, const SizeRange&) {
  const float l = d.uniformf(0.172f, 0.195f);
  const float handle_w = d.uniformf(0.012f, 0.016f), handle_t = d.uniformf(0.008f, 0.011f);
  const float head_l = 0.026f, neck_l = 0.03f;
  const float handle_l = l - head_l - neck_l;
  const Colour colour =
      vary(d, pick(d, {rgb(40, 120, 200), rgb(220, 60, 80), rgb(60, 170, 90), rgb(240, 240, 240)}), 10);
  Mesh handle = prism(rounded_rectangle(handle_w, handle_l, 0.45f * handle_w, 4), 0, handle_t);
  translate(handle, Vec3(0, 0.5f * l - 0.5f * handle_l, 0));
  const float y_head = -0.5f * l;
  return combine({painted(std::move(handle), colour),
                  painted(box(Vec3(-0.003f, y_head + head_l - 0.002f, 0),
                              Vec3(0.003f, y_head + head_l + neck_l + 0.002f, 0.005f)),
                          colour),
                  painted(translated(prism(rounded_rectangle(0.012f, head_l, 0.005f, 3), 0, 0.005f),
                                     Vec3(0, y_head + 0.5f * head_l, 0)),
                          colour),
                  painted(box(Vec3(-0.005f, y_head + 0.002f, 0.0045f),
                              Vec3(0.005f, y_head + head_l - 0.002f, d.uniformf(0.015f, 0.018f))),
                          vary(d, rgb(235, 240, 245), 10))});
}

Mesh soap(RandomDraw& d, const SizeRange&) {
  const float sx = d.uniformf(0.052f, 0.068f), sy = d.uniformf(0.082f, 0.098f),
              h = d.uniformf(0.022f, 0.033f);
  const float c = 0.35f * h;  // rounded edges
  std::vector<Vec2> profile{Vec2(0, 0), Vec2(1 - c, 0)};
  for (int i = 1; i < 6; ++i) {
    const float a = 0.5f * kPi * static_cast<float>(i) / 6.0f;
    profile.emplace_back(1 - c + c * std::sin(a), c - c * std::cos(a));
  }
  profile.emplace_back(1, c);
  profile.emplace_back(1, h - c);
  for (int i = 1; i < 6; ++i) {
    const float a = 0.5f * kPi * static_cast<float>(i) / 6.0f;
    profile.emplace_back(1 - c + c * std::cos(a), h - c + c * std::sin(a));
  }
  profile.emplace_back(1 - c, h);
  profile.emplace_back(0, h);
  Mesh m = lathe(profile, 40);
  scale(m, Vec3(0.5f * sx, 0.5f * sy, 1.0f));
  return painted(
      std::move(m),
      vary(d, pick(d, {rgb(245, 240, 230), rgb(240, 200, 210), rgb(200, 230, 200), rgb(230, 210, 150)})));
}

Mesh candle(RandomDraw& d, const SizeRange&) {
  const float r = 0.5f * d.uniformf(0.055f, 0.095f), h = d.uniformf(0.06f, 0.18f);
  return combine(
      {painted(
           bevelled_cylinder(r, 0, h, 0.002f, 40),
           vary(d, pick(d, {rgb(250, 248, 240), rgb(240, 220, 180), rgb(200, 40, 40), rgb(230, 230, 240)}),
                6)),
       painted(cylinder(0.0012f, h - 0.002f, h + 0.01f, 8), rgb(25, 25, 25))});
}

Mesh vase(RandomDraw& d, const SizeRange&) {
  const float rmax = 0.5f * d.uniformf(0.085f, 0.155f), h = d.uniformf(0.16f, 0.33f);
  // Control points (r, z) of the silhouette, smoothed by cosine interpolation.
  const float neck = std::max(rmax * d.uniformf(0.4f, 0.6f), 0.02f);
  const std::vector<Vec2> control{
      Vec2(rmax * d.uniformf(0.55f, 0.7f), 0), Vec2(rmax, h * d.uniformf(0.3f, 0.45f)),
      Vec2(neck, h * d.uniformf(0.75f, 0.85f)), Vec2(neck * d.uniformf(1.1f, 1.4f), h)};
  std::vector<Vec2> outer;
  for (std::size_t k = 0; k + 1 < control.size(); ++k) {
    for (int i = 0; i < 8; ++i) {
      const float s = static_cast<float>(i) / 8.0f, w = 0.5f * (1 - std::cos(kPi * s));
      outer.emplace_back(control[k].x() + w * (control[k + 1].x() - control[k].x()),
                         control[k].y() + s * (control[k + 1].y() - control[k].y()));
    }
  }
  outer.push_back(control.back());
  return painted(vessel(outer, 0.004f, 0.008f, 48),
                 vary(d, pick(d, {rgb(30, 80, 150), rgb(240, 240, 235), rgb(170, 90, 50), rgb(60, 120, 100),
                                  rgb(200, 60, 60)})));
}

Mesh plant_pot(RandomDraw& d, const SizeRange&) {
  const float top = 0.5f * d.uniformf(0.095f, 0.185f), bottom = top * d.uniformf(0.7f, 0.8f);
  const bool plant = d.chance(0.75);
  const float h = plant ? d.uniformf(0.08f, 0.13f) : d.uniformf(0.08f, 0.19f);
  const float rim = std::min(0.015f, 0.15f * h), wall = 0.006f;
  Mesh pot = vessel({Vec2(bottom, 0), Vec2(0.97f * top, h - rim), Vec2(top, h - rim), Vec2(top, h)}, wall,
                    0.01f, 40);
  const Colour clay =
      vary(d, pick(d, {rgb(180, 90, 50), rgb(240, 240, 235), rgb(60, 60, 60), rgb(90, 130, 160)}), 8);
  std::vector<Mesh> parts{painted(std::move(pot), clay)};
  // A disc of soil just inside the wall, below the rim.
  const float soil_top = h - rim - 0.01f, soil_bottom = soil_top - 0.006f;
  const float inner_r = bottom + (0.97f * top - bottom) * soil_bottom / (h - rim) - 1.15f * wall;
  parts.push_back(painted(cylinder(inner_r, soil_bottom, soil_top, 40), rgb(70, 45, 25)));
  if (plant) {
    const float leaves_r = top * d.uniformf(0.7f, 1.0f), leaves_h = d.uniformf(0.03f, 0.05f);
    const float stem_top = soil_top + d.uniformf(0.01f, 0.03f);
    parts.push_back(painted(cylinder(0.004f, soil_bottom, stem_top + 0.01f, 8), rgb(60, 100, 40)));
    parts.push_back(
        translated(painted(ellipsoid(Vec3(leaves_r, leaves_r, leaves_h), 24), vary(d, rgb(50, 130, 50), 20)),
                   Vec3(0, 0, stem_top + leaves_h)));
  }
  return combine(std::move(parts));
}

Mesh orange(RandomDraw& d, const SizeRange&) {
  const float r = 0.5f * d.uniformf(0.065f, 0.088f);
  Mesh m = ellipsoid(Vec3(r, r, r * d.uniformf(0.92f, 1.0f)), 32);
  return painted(std::move(m), vary(d, rgb(240, 140, 20), 12));
}

Mesh pear(RandomDraw& d, const SizeRange&) {
  const float r1 = 0.5f * d.uniformf(0.062f, 0.078f), r2 = r1 * d.uniformf(0.5f, 0.6f);
  const float h = d.uniformf(0.085f, 0.11f);
  const float c1 = r1, c2 = h - r2;
  auto radius = [&](float z) {
    const float lower = std::sqrt(std::max(0.0f, r1 * r1 - (z - c1) * (z - c1)));
    const float upper = std::sqrt(std::max(0.0f, r2 * r2 - (z - c2) * (z - c2)));
    const float cone = (z > c1 && z < c2) ? r1 + (r2 - r1) * (z - c1) / (c2 - c1) : 0.0f;
    return std::max({lower, upper, cone});
  };
  const float z0 = 0.05f * r1;  // a small flat base to stand on
  std::vector<Vec2> profile{Vec2(0, z0)};
  const int steps = 28;
  for (int i = 0; i <= steps; ++i) {
    const float z = z0 + (h - z0) * static_cast<float>(i) / static_cast<float>(steps);
    const float r = radius(z);
    if (r > 1e-4f) profile.emplace_back(r, z);
  }
  profile.emplace_back(0, profile.back().y());
  Mesh stem = cylinder(0.0015f, 0, 0.014f, 8);
  rotate(stem, rot_y(d.uniformf(0.1f, 0.35f)));
  translate(stem, Vec3(0, 0, profile.back().y() - 0.003f));
  return combine({painted(lathe(profile, 32),
                          vary(d, pick(d, {rgb(190, 200, 70), rgb(150, 170, 50), rgb(210, 170, 60)}), 10)),
                  painted(std::move(stem), rgb(100, 70, 40))});
}

}  // namespace

void add_household(std::vector<CategoryBuilder>& table) {
  table.push_back({{"spoon", size_range(0.03f, 0.14f, 0.01f, 0.05f, 0.20f, 0.025f)}, spoon});
  table.push_back({{"fork", size_range(0.02f, 0.16f, 0.01f, 0.03f, 0.21f, 0.02f)}, fork});
  table.push_back({{"knife", size_range(0.015f, 0.18f, 0.008f, 0.03f, 0.25f, 0.02f)}, knife});
  table.push_back({{"toothbrush", size_range(0.012f, 0.17f, 0.015f, 0.02f, 0.20f, 0.03f)}, toothbrush});
  table.push_back({{"soap", size_range(0.05f, 0.08f, 0.02f, 0.07f, 0.10f, 0.035f)}, soap});
  table.push_back({{"candle", size_range(0.05f, 0.05f, 0.06f, 0.10f, 0.10f, 0.20f)}, candle});
  table.push_back({{"vase", size_range(0.08f, 0.08f, 0.15f, 0.16f, 0.16f, 0.35f)}, vase});
  table.push_back({{"plant pot", size_range(0.09f, 0.09f, 0.08f, 0.20f, 0.20f, 0.20f)}, plant_pot});
  table.push_back({{"orange", size_range(0.06f, 0.06f, 0.06f, 0.09f, 0.09f, 0.09f)}, orange});
  table.push_back({{"pear", size_range(0.06f, 0.06f, 0.08f, 0.08f, 0.08f, 0.12f)}, pear});
}

}  // namespace gopla::geometry::detail
