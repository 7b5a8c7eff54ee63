// Whether a placed object stands where a plan says, on footprints in the
// support frame (x right, y away, z up): the benchmark's placement accuracy
// (docs/benchmark.md) and the planners' own check of the pose they return
// (`on_unsatisfiable`) use this one definition.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "gopla/geometry/footprint.hpp"
#include "gopla/types/plans.hpp"

namespace gopla::geometry {

struct PlanCheckOptions {
  double half_width_deg = 45;  // the relation's sector: ±45° around its direction (the authors' width)
  double max_gap = 0.20;       // m: the most the two footprints may lie apart
  double on_tolerance = 0.02;  // m: `on` -- the object's base this close to the anchor's top
};

// One plan judged against the placed object.
struct PlanCheck {
  Plan plan;
  bool holds = false;
  double angle_error_deg = 0;  // between (object − anchor centre) and the relation's direction; 0 for `on`
  double gap = 0;              // m, between the footprints (0 when they touch or overlap)
  std::string why;             // empty when it holds: "direction", "gap", "not_over_anchor", "not_on_top"
};

// Whether `object` (the placed object's footprint) stands in `relation` to
// `anchor`. Directions: the angle from the anchor's footprint centre to the
// object's within half_width_deg of the relation's direction (inclusive), and
// the footprints at most max_gap apart (inclusive). `on`: the object's centre
// over the anchor's hull (its edge included) and its lowest point within
// on_tolerance of the anchor's top.
[[nodiscard]] PlanCheck check_plan(const Footprint& anchor, const Footprint& object, const Plan& plan,
                                   const PlanCheckOptions& options = {});

// Whether point `p` lies inside the convex counter-clockwise polygon `hull`
// or on its boundary (within `tolerance` m).
[[nodiscard]] bool inside_convex_hull(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& p,
                                      double tolerance = 1e-9);

// The angle between two directions in degrees, in [0, 180].
[[nodiscard]] double angle_between_deg(double a_radians, double b_radians);

}  // namespace gopla::geometry
