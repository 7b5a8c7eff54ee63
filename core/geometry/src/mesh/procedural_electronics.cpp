// Electronics and desk objects: laptop (open), monitor, keyboard, mouse, phone,
// tablet, remote, speaker, headphones, clock, lamp.
#include <cmath>

#include "mesh/procedural_shapes.hpp"

namespace gopla::geometry::detail {
namespace {

Colour casing(RandomDraw& d) {
  return vary(d, pick(d, {rgb(30, 30, 32), rgb(60, 60, 65), rgb(190, 190, 195), rgb(235, 235, 235)}), 6);
}
const Colour kScreen = rgb(15, 20, 35);

// A slab with rounded corners lying on z = 0 (phones, tablets, remotes), with a screen inset on top.
Mesh slab(float x, float y, float z, float corner, const Colour& body, const Colour* screen, float border) {
  std::vector<Mesh> parts{painted(prism(rounded_rectangle(x, y, corner, 4), 0, z), body)};
  if (screen != nullptr) {
    parts.push_back(
        painted(prism(rounded_rectangle(x - 2 * border, y - 2 * border, std::max(corner - border, 0.001f), 4),
                      z - 0.0004f, z + 0.0003f),
                *screen));
  }
  return combine(std::move(parts));
}

Mesh laptop(RandomDraw& d, const SizeRange&) {
  const float w = d.uniformf(0.31f, 0.39f);
  const float depth = std::clamp(w * d.uniformf(0.64f, 0.7f), 0.2f, 0.23f);
  const float base_h = d.uniformf(0.015f, 0.022f);
  const float lid_t = d.uniformf(0.005f, 0.008f);
  const float lid_l = depth * d.uniformf(0.92f, 1.0f);
  // Tilted back from vertical, as far as keeps the whole within 28 cm of depth.
  const float max_tilt = std::asin(std::clamp((0.275f - depth - lid_t) / lid_l, 0.05f, 0.5f));
  const float tilt = d.uniformf(0.6f * max_tilt, max_tilt);
  const Colour colour = casing(d);
  Mesh lid = painted(box(Vec3(-0.5f * w, 0, 0), Vec3(0.5f * w, lid_t, lid_l)), colour);
  Mesh display =
      painted(box(Vec3(-0.46f * w, -0.0004f, 0.012f), Vec3(0.46f * w, 0.0002f, lid_l - 0.01f)), kScreen);
  Mesh screen = combine({std::move(lid), std::move(display)});
  rotate(screen, rot_x(-tilt));  // the top goes back (+y)
  translate(screen, Vec3(0, 0.5f * depth - lid_t, base_h - 0.002f));
  Mesh base = painted(box(Vec3(-0.5f * w, -0.5f * depth, 0), Vec3(0.5f * w, 0.5f * depth, base_h)), colour);
  Mesh keys = painted(box(Vec3(-0.42f * w, -0.05f * depth, base_h - 0.0004f),
                          Vec3(0.42f * w, 0.4f * depth, base_h + 0.0004f)),
                      vary(d, rgb(40, 40, 45), 5));
  return combine({std::move(base), std::move(keys), std::move(screen)});
}

Mesh monitor(RandomDraw& d, const SizeRange&) {
  const float w = d.uniformf(0.48f, 0.68f);
  const float panel_h = w * d.uniformf(0.56f, 0.62f);
  const float panel_t = d.uniformf(0.015f, 0.045f);
  const float foot_d = d.uniformf(0.14f, 0.22f), foot_w = d.uniformf(0.2f, 0.3f),
              foot_h = d.uniformf(0.01f, 0.015f);
  const float lift = d.uniformf(0.04f, 0.08f);
  const float neck_w = d.uniformf(0.04f, 0.07f), neck_t = d.uniformf(0.02f, 0.03f);
  const float neck_y = 0.2f * foot_d;  // behind the panel
  const Colour colour = casing(d);
  const float panel_y0 = neck_y - 0.5f * neck_t - panel_t;
  return combine(
      {painted(box(Vec3(-0.5f * foot_w, -0.5f * foot_d, 0), Vec3(0.5f * foot_w, 0.5f * foot_d, foot_h)),
               colour),
       painted(box(Vec3(-0.5f * neck_w, neck_y - 0.5f * neck_t, foot_h - 0.002f),
                   Vec3(0.5f * neck_w, neck_y + 0.5f * neck_t, lift + 0.5f * panel_h)),
               colour),
       painted(box(Vec3(-0.5f * w, panel_y0, lift), Vec3(0.5f * w, panel_y0 + panel_t, lift + panel_h)),
               colour),
       painted(box(Vec3(-0.48f * w, panel_y0 - 0.0005f, lift + 0.02f),
                   Vec3(0.48f * w, panel_y0 + 0.0003f, lift + panel_h - 0.01f)),
               kScreen)});
}

Mesh keyboard(RandomDraw& d, const SizeRange&) {
  const float w = d.uniformf(0.3f, 0.45f), depth = d.uniformf(0.115f, 0.16f);
  const float base_h = d.uniformf(0.012f, 0.02f), key_h = d.uniformf(0.006f, 0.01f);
  const float pitch = 0.019f, key = 0.0155f, margin = 0.01f;
  const Colour colour = casing(d);
  const Colour key_colour = vary(d, colour, 10);
  std::vector<Mesh> parts{
      painted(box(Vec3(-0.5f * w, -0.5f * depth, 0), Vec3(0.5f * w, 0.5f * depth, base_h)), colour)};
  const int cols = static_cast<int>((w - 2 * margin) / pitch);
  const int rows = std::min(6, static_cast<int>((depth - 2 * margin) / pitch));
  const float x0 = -0.5f * static_cast<float>(cols) * pitch, y0 = -0.5f * static_cast<float>(rows) * pitch;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      float left = x0 + static_cast<float>(c) * pitch, right = left + key;
      // The space bar: one long key in the middle of the front row.
      const int bar_from = cols / 4, bar_to = cols / 2;
      if (r == 0 && c > bar_from && c <= bar_to) continue;
      if (r == 0 && c == bar_from) right = x0 + static_cast<float>(bar_to) * pitch + key;
      const float front = y0 + static_cast<float>(r) * pitch;
      parts.push_back(painted(
          box(Vec3(left, front, base_h - 0.002f), Vec3(right, front + key, base_h + key_h)), key_colour));
    }
  }
  return combine(std::move(parts));
}

Mesh mouse(RandomDraw& d, const SizeRange&) {
  const float w = d.uniformf(0.055f, 0.07f), l = d.uniformf(0.095f, 0.125f), h = d.uniformf(0.032f, 0.04f);
  std::vector<Vec2> profile{Vec2(0, 0), Vec2(1, 0), Vec2(1, 0.15f)};
  for (int i = 1; i < 12; ++i) {
    const float a = 0.5f * kPi * static_cast<float>(i) / 12.0f;
    profile.emplace_back(std::cos(a), 0.15f + 0.85f * std::sin(a));
  }
  profile.emplace_back(0, 1);
  Mesh shell = lathe(profile, 32);
  scale(shell, Vec3(0.5f * w, 0.5f * l, h));
  const Colour colour = casing(d);
  Mesh wheel = cylinder(0.009f, -0.0015f, 0.0015f, 16);
  rotate(wheel, rot_y(0.5f * kPi));
  translate(wheel, Vec3(0, -0.22f * l, 0.93f * h));
  return combine({painted(std::move(shell), colour), painted(std::move(wheel), rgb(70, 70, 75))});
}

Mesh phone(RandomDraw& d, const SizeRange&) {
  const Colour screen = kScreen;
  return slab(d.uniformf(0.067f, 0.082f), d.uniformf(0.135f, 0.165f), d.uniformf(0.0075f, 0.0105f),
              d.uniformf(0.008f, 0.011f), casing(d), &screen, 0.003f);
}

Mesh tablet(RandomDraw& d, const SizeRange&) {
  const Colour screen = kScreen;
  return slab(d.uniformf(0.16f, 0.195f), d.uniformf(0.235f, 0.275f), d.uniformf(0.0062f, 0.0085f),
              d.uniformf(0.01f, 0.015f), casing(d), &screen, 0.01f);
}

Mesh remote(RandomDraw& d, const SizeRange&) {
  const float w = d.uniformf(0.042f, 0.056f), l = d.uniformf(0.15f, 0.21f), t = d.uniformf(0.016f, 0.024f);
  std::vector<Mesh> parts{slab(w, l, t, 0.4f * w, rgb(35, 35, 38), nullptr, 0)};
  const int rows = static_cast<int>(0.55f * l / 0.014f);
  for (int r = 0; r < rows; ++r) {
    for (int c = -1; c <= 1; ++c) {
      const Colour colour = (r == rows - 1 && c == 1) ? rgb(200, 40, 40) : rgb(120, 120, 125);
      parts.push_back(
          translated(painted(cylinder(0.0035f, t - 0.001f, t + 0.0015f, 12), colour),
                     Vec3(static_cast<float>(c) * 0.3f * w, -0.3f * l + static_cast<float>(r) * 0.014f, 0)));
    }
  }
  return combine(std::move(parts));
}

Mesh speaker(RandomDraw& d, const SizeRange&) {
  const Colour colour = casing(d);
  if (d.chance(0.35)) {  // a round smart speaker
    const float r = 0.5f * d.uniformf(0.09f, 0.15f), h = d.uniformf(0.13f, 0.22f);
    return combine({painted(bevelled_cylinder(r, 0, h, 0.01f, 40), vary(d, rgb(90, 90, 95), 20)),
                    painted(cylinder(0.8f * r, h - 0.002f, h + 0.001f, 40), colour)});
  }
  const float w = d.uniformf(0.1f, 0.19f), depth = d.uniformf(0.1f, 0.19f), h = d.uniformf(0.14f, 0.29f);
  std::vector<Mesh> parts{
      painted(box(Vec3(-0.5f * w, -0.5f * depth, 0), Vec3(0.5f * w, 0.5f * depth, h)), colour)};
  // Two drivers on the front (-y): a woofer low, a tweeter high.
  const float woofer = std::min(0.38f * w, 0.3f * h), tweeter = 0.4f * woofer;
  const float centres[2][2] = {{woofer, 0.1f * h + woofer}, {tweeter, 0.85f * h - tweeter}};
  for (const auto& [radius, zc] : centres) {
    Mesh driver = cylinder(radius, -0.001f, 0.004f, 32);
    rotate(driver, rot_x(0.5f * kPi));  // axis along -y
    translate(driver, Vec3(0, -0.5f * depth, zc));
    parts.push_back(painted(std::move(driver), rgb(20, 20, 22)));
  }
  return combine(std::move(parts));
}

Mesh headphones(RandomDraw& d, const SizeRange&) {
  const float cup_r = d.uniformf(0.036f, 0.046f), cup_t = d.uniformf(0.025f, 0.033f);
  const float gap = d.uniformf(0.095f, 0.12f);
  const float band_r = d.uniformf(0.006f, 0.008f);
  const float height = d.uniformf(0.178f, 0.212f);
  const float arc = 0.5f * gap + 0.5f * cup_t;  // the band runs from cup centre to cup centre
  const float stretch = (height - cup_r - band_r) / arc;
  const Colour colour = casing(d);
  std::vector<Mesh> parts;
  for (const float side : {-1.0f, 1.0f}) {
    Mesh cup = bevelled_cylinder(cup_r, -0.5f * cup_t, 0.5f * cup_t, 0.006f, 32);
    rotate(cup, rot_y(0.5f * kPi));  // axis along x
    translate(cup, Vec3(side * arc, 0, cup_r));
    parts.push_back(painted(std::move(cup), colour));
  }
  std::vector<Vec3> path;
  for (int i = 0; i <= 32; ++i) {
    const float a = kPi * static_cast<float>(i) / 32.0f;
    path.emplace_back(arc * std::cos(a), 0, cup_r + stretch * arc * std::sin(a));
  }
  parts.push_back(painted(tube(path, band_r, 12), vary(d, colour, 15)));
  return combine(std::move(parts));
}

Mesh clock(RandomDraw& d, const SizeRange&) {
  const float r = 0.5f * d.uniformf(0.085f, 0.165f), depth = d.uniformf(0.04f, 0.06f);
  const float feet = d.uniformf(0.006f, 0.012f);
  const Colour colour = pick(d, {rgb(180, 30, 35), rgb(30, 30, 35), rgb(200, 200, 205), rgb(40, 90, 160)});
  auto along_y = [](Mesh m, const Vec3& at) {
    rotate(m, rot_x(0.5f * kPi));  // lathe axis z -> -y
    return std::move(translate(m, at));
  };
  const float zc = feet + r;
  std::vector<Mesh> parts{
      painted(along_y(bevelled_cylinder(r, -0.5f * depth, 0.5f * depth, 0.006f, 48), Vec3(0, 0, zc)), colour),
      painted(along_y(cylinder(0.85f * r, 0, 0.0015f, 48), Vec3(0, -0.5f * depth, zc)), rgb(245, 245, 240))};
  // Hands at a time drawn from the seed.
  const float hour = d.uniformf(0, 2 * kPi), minute = d.uniformf(0, 2 * kPi);
  for (const auto& [angle, length] : {std::pair{hour, 0.45f * r}, std::pair{minute, 0.7f * r}}) {
    Mesh hand =
        box(Vec3(-0.002f, -0.5f * depth - 0.003f, -0.1f * r), Vec3(0.002f, -0.5f * depth - 0.0015f, length));
    hand.vertices = rot_y(angle) * hand.vertices;
    parts.push_back(painted(translated(std::move(hand), Vec3(0, 0, zc)), rgb(20, 20, 20)));
  }
  for (const float side : {-1.0f, 1.0f}) {
    parts.push_back(painted(box(Vec3(side * 0.55f * r - 0.006f, -0.3f * depth, 0),
                                Vec3(side * 0.55f * r + 0.006f, 0.3f * depth, feet + 0.01f)),
                            colour));
  }
  return combine(std::move(parts));
}

Mesh lamp(RandomDraw& d, const SizeRange&) {
  const float base_r = d.uniformf(0.06f, 0.09f), base_h = d.uniformf(0.02f, 0.03f);
  const float shade_r = d.uniformf(0.08f, 0.118f), shade_top = shade_r * d.uniformf(0.55f, 0.75f);
  const float shade_h = d.uniformf(0.12f, 0.18f);
  const float h = d.uniformf(0.28f, 0.47f);
  const float pole_r = d.uniformf(0.006f, 0.01f);
  // The shade: a vessel built upside down (its floor is the shade's top), then turned over.
  Mesh shade = vessel({Vec2(shade_top, 0), Vec2(shade_r, shade_h)}, 0.003f, 0.003f, 48);
  rotate(shade, rot_x(kPi));
  translate(shade, Vec3(0, 0, h));
  const Colour colour = casing(d);
  return combine({painted(bevelled_cylinder(base_r, 0, base_h, 0.006f, 48), colour),
                  painted(cylinder(pole_r, base_h - 0.002f, h - 0.001f, 16), colour),
                  painted(std::move(shade),
                          vary(d, pick(d, {rgb(240, 230, 210), rgb(250, 250, 245), rgb(60, 90, 120)}), 8))});
}

}  // namespace

void add_electronics(std::vector<CategoryBuilder>& table) {
  table.push_back({{"laptop", size_range(0.30f, 0.20f, 0.18f, 0.40f, 0.28f, 0.30f)}, laptop});
  table.push_back({{"monitor", size_range(0.45f, 0.12f, 0.30f, 0.70f, 0.25f, 0.50f)}, monitor});
  table.push_back({{"keyboard", size_range(0.28f, 0.10f, 0.02f, 0.46f, 0.17f, 0.04f)}, keyboard});
  table.push_back({{"mouse", size_range(0.05f, 0.09f, 0.03f, 0.075f, 0.13f, 0.045f)}, mouse});
  table.push_back({{"phone", size_range(0.065f, 0.13f, 0.007f, 0.085f, 0.17f, 0.012f)}, phone});
  table.push_back({{"tablet", size_range(0.15f, 0.22f, 0.006f, 0.20f, 0.28f, 0.01f)}, tablet});
  table.push_back({{"remote", size_range(0.04f, 0.14f, 0.015f, 0.06f, 0.22f, 0.03f)}, remote});
  table.push_back({{"speaker", size_range(0.08f, 0.08f, 0.12f, 0.20f, 0.20f, 0.30f)}, speaker});
  table.push_back({{"headphones", size_range(0.15f, 0.07f, 0.17f, 0.20f, 0.10f, 0.22f)}, headphones});
  table.push_back({{"clock", size_range(0.08f, 0.05f, 0.08f, 0.20f, 0.08f, 0.20f)}, clock});
  table.push_back({{"lamp", size_range(0.12f, 0.12f, 0.25f, 0.25f, 0.25f, 0.50f)}, lamp});
}

}  // namespace gopla::geometry::detail
