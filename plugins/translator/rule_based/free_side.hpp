// "Next to": the side of an anchor (left, right, front, behind) with the most
// free room for the object, from the other detections' footprints and the
// support's extent.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "gopla/types/detections.hpp"
#include "gopla/types/relation.hpp"

namespace gopla::plugins::rule_based {

struct SideRoom {
  Relation side = Relation::Right;
  double room = 0;  // metres of free space beyond the anchor's footprint, capped at kRoomCap
};

// Room beyond this does not make a side better: a metre of clear desk is as good as two.
inline constexpr double kRoomCap = 1.0;
// Rooms within this of each other tie, and the preference order decides.
inline constexpr double kRoomTolerance = 0.01;

// The free room on each of the four sides of `anchor`, in the corridor as wide
// as the object (its smaller planar extent, since the planner may turn it).
// Obstacles are the other detections' footprints (those under or over the
// anchor's centre, stacked on it or carrying it, are skipped) and the support's
// edge when its extent is known.
[[nodiscard]] std::array<SideRoom, 4> side_rooms(const Detections& detections, const Detection& anchor,
                                                 const Eigen::Vector2d& object_size);

// The side with the most room; ties (within kRoomTolerance) go to the earliest in `preference`.
[[nodiscard]] SideRoom best_side(const std::array<SideRoom, 4>& rooms,
                                 const std::vector<Relation>& preference);

// Corners of a detection's footprint in the support plane.
[[nodiscard]] std::array<Eigen::Vector2d, 4> footprint_corners(const Detection& d);

}  // namespace gopla::plugins::rule_based
