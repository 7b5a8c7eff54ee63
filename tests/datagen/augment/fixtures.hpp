// Hand-made layouts and random ones for the augmentation tests.
#pragma once

#include <string>
#include <vector>

#include "gopla/datagen/rng.hpp"
#include "gopla/geometry/categories.hpp"
#include "gopla/geometry/layout.hpp"

namespace gopla::datagen::test {

inline const geometry::CategoryTable& table() {
  static const geometry::CategoryTable t =
      geometry::CategoryTable::load(geometry::CategoryTable::default_file());
  return t;
}

inline geometry::LayoutObject object(int id, const std::string& category, double x, double y, int on = 0,
                                     double yaw = 0.0) {
  geometry::LayoutObject o;
  o.id = id;
  o.category = category;
  o.position = {x, y};
  o.yaw = yaw;
  o.on = on;
  o.seed = static_cast<std::uint64_t>(id) * 7;
  return o;
}

// An office desk seen from the chair (x right, y away). By eqs. 5-6:
// keyboard root; mug -> keyboard right-behind; mouse -> keyboard right;
// monitor -> mug left; notebook -> monitor left-front; pen on notebook;
// phone -> notebook front.
inline geometry::Layout desk() {
  geometry::Layout l;
  l.source = "desk";
  l.support_size = {1.2, 0.7};
  l.objects = {object(2, "keyboard", 0.00, -0.05),        object(3, "mouse", 0.28, -0.05),
               object(4, "mug", 0.12, 0.20, 0, 0.4),      object(5, "monitor", -0.15, 0.28),
               object(6, "phone", -0.35, -0.10, 0, -0.2), object(7, "notebook", -0.40, 0.15, 0, 0.3),
               object(8, "pen", -0.38, 0.16, 7)};
  return l;
}

// A second desk that shares the keyboard -> mouse edge; its mouse has a child
// (a mug behind it, with a spoon right-front of the mug).
inline geometry::Layout other_desk() {
  geometry::Layout l;
  l.source = "other desk";
  l.objects = {object(1, "keyboard", 0.05, 0.00), object(2, "mouse", 0.30, 0.02),
               object(3, "mug", 0.33, 0.20),      object(4, "spoon", 0.45, 0.14),
               object(5, "lamp", -0.30, 0.20),    object(6, "book", -0.32, -0.05)};
  return l;
}

// n objects at random on a 1.2 x 0.8 table, categories from `categories`;
// about one in five rests on an earlier object (close to it).
inline geometry::Layout random_layout(std::uint64_t seed, int n, const std::vector<std::string>& categories) {
  Rng rng(seed);
  geometry::Layout l;
  for (int i = 0; i < n; ++i) {
    geometry::LayoutObject o;
    o.id = 2 + i;
    o.category = categories[static_cast<std::size_t>(rng.below(categories.size()))];
    o.position = {rng.uniform(-0.6, 0.6), rng.uniform(-0.4, 0.4)};
    o.yaw = rng.uniform(-3.14, 3.14);
    o.seed = rng.next();
    if (i > 0 && rng.bernoulli(0.2)) {
      const auto& below = l.objects[static_cast<std::size_t>(rng.below(static_cast<std::uint64_t>(i)))];
      o.on = below.id;
      o.position = below.position + Eigen::Vector2d(rng.uniform(-0.02, 0.02), rng.uniform(-0.02, 0.02));
    }
    l.objects.push_back(o);
  }
  return l;
}

}  // namespace gopla::datagen::test
