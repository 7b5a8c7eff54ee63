#include "gopla/types/relation.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>

namespace gopla {

std::string_view to_string(Relation r) {
  switch (r) {
    case Relation::Left:
      return "left";
    case Relation::Right:
      return "right";
    case Relation::Front:
      return "front";
    case Relation::Behind:
      return "behind";
    case Relation::LeftFront:
      return "left-front";
    case Relation::LeftBehind:
      return "left-behind";
    case Relation::RightFront:
      return "right-front";
    case Relation::RightBehind:
      return "right-behind";
    case Relation::On:
      return "on";
  }
  return "?";
}

std::optional<Relation> parse_relation(std::string_view text) {
  std::string s;
  for (char c : text) {
    const auto uc = static_cast<unsigned char>(c);
    s += (c == '_' || c == ' ') ? '-' : static_cast<char>(std::tolower(uc));
  }
  if (s == "back") s = "behind";
  if (s == "front-left") s = "left-front";
  if (s == "front-right") s = "right-front";
  if (s == "behind-left" || s == "back-left" || s == "left-back") s = "left-behind";
  if (s == "behind-right" || s == "back-right" || s == "right-back") s = "right-behind";
  if (s == "on-top" || s == "on-top-of" || s == "top") s = "on";
  for (Relation r : kAllRelations) {
    if (to_string(r) == s) return r;
  }
  return std::nullopt;
}

std::optional<double> relation_angle(Relation r) {
  constexpr double q = std::numbers::pi / 4;
  switch (r) {
    case Relation::Right:
      return 0.0;
    case Relation::RightBehind:
      return q;
    case Relation::Behind:
      return 2 * q;
    case Relation::LeftBehind:
      return 3 * q;
    case Relation::Left:
      return 4 * q;
    case Relation::LeftFront:
      return -3 * q;
    case Relation::Front:
      return -2 * q;
    case Relation::RightFront:
      return -q;
    case Relation::On:
      return std::nullopt;
  }
  return std::nullopt;
}

Relation relation_for_angle(double angle) {
  constexpr double q = std::numbers::pi / 4;
  // Sector k covers [k*45° - 22.5°, k*45° + 22.5°); k = 0 is +x (right).
  double a = std::fmod(angle, 2 * std::numbers::pi);
  if (a < 0) a += 2 * std::numbers::pi;  // now in [0, 2π)
  int k = static_cast<int>(std::floor((a + q / 2) / q)) % 8;
  if (k < 0) k += 8;
  static constexpr std::array<Relation, 8> by_sector{
      Relation::Right, Relation::RightBehind, Relation::Behind, Relation::LeftBehind,
      Relation::Left,  Relation::LeftFront,   Relation::Front,  Relation::RightFront};
  return by_sector[static_cast<std::size_t>(k)];
}

}  // namespace gopla
