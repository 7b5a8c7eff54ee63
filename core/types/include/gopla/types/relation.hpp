// The spatial relations of the paper's set D (DESIGN §6), in the support frame:
// x to the viewer's right, y away from the viewer, z up.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace gopla {

enum class Relation : std::uint8_t {
  Left,
  Right,
  Front,
  Behind,
  LeftFront,
  LeftBehind,
  RightFront,
  RightBehind,
  On
};

inline constexpr std::array<Relation, 9> kAllRelations{
    Relation::Left,       Relation::Right,      Relation::Front,       Relation::Behind, Relation::LeftFront,
    Relation::LeftBehind, Relation::RightFront, Relation::RightBehind, Relation::On};

// "left", "right", "front", "behind", "left-front", ..., "on".
[[nodiscard]] std::string_view to_string(Relation r);

// Accepts the canonical names and "left_front"/"front-left"/"front left" spellings.
[[nodiscard]] std::optional<Relation> parse_relation(std::string_view text);

// Direction of the relation in the support plane, radians from +x (counter-
// clockwise seen from above); empty for On.
[[nodiscard]] std::optional<double> relation_angle(Relation r);

// The planar relation whose 45°-wide sector holds `angle` (radians from +x).
[[nodiscard]] Relation relation_for_angle(double angle);

}  // namespace gopla
