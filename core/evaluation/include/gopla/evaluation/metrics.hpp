// The benchmark's metrics (paper §IV-A; defined in docs/benchmark.md), on
// footprints and poses that the caller has put in one evaluation frame: the
// support frame of DESIGN §6 as the viewer sees it (x right, y away, z up, the
// support surface at z = 0).
//
//   PA  placement accuracy: every plan of the case holds for the placed object;
//   PP  physical plausibility: the object collides with nothing but its
//       receptacle and stands over the support;
//   SR  success: PA and PP together.
//
// The collision judges live in plausibility.hpp; this file is pure geometry.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "gopla/geometry/footprint.hpp"
#include "gopla/geometry/plan_check.hpp"
#include "gopla/types/plans.hpp"

namespace gopla::evaluation {

// PA's definition is the geometry layer's plan check: the planners check the
// pose they return by the same (gopla/geometry/plan_check.hpp).
using AccuracyOptions = geometry::PlanCheckOptions;
using PlanCheck = geometry::PlanCheck;
using geometry::angle_between_deg;
using geometry::check_plan;

// Whether point `p` lies inside the convex counter-clockwise polygon `hull`
// or on its boundary (within `tolerance` m).
[[nodiscard]] inline bool inside_convex(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& p,
                                        double tolerance = 1e-9) {
  return geometry::inside_convex_hull(hull, p, tolerance);
}

}  // namespace gopla::evaluation
