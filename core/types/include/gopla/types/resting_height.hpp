// The height a placed object rests at: the support plane, or the top of the
// `on` anchor under it. Cost terms (through CostSet), planners and the exact
// pose check must agree on it, so it is defined once, here.
#pragma once

#include <Eigen/Core>

#include "gopla/types/detections.hpp"
#include "gopla/types/plans.hpp"
#include "gopla/types/pose.hpp"

namespace gopla {

// True when (x, y) lies inside the detection's footprint box grown by `margin`.
[[nodiscard]] bool footprint_contains(const Detection& d, double x, double y, double margin = 0.0);

// The anchor whose top the pose (x, y) rests on: the anchor of an `on` plan
// whose footprint (oriented box, grown by `margin`) holds the point; null if none.
[[nodiscard]] const Detection* on_anchor_at(const Detections& detections, const Plans* plans, double x,
                                            double y, double margin = 0.0);

// Height of the object frame above the support plane for every pose: the top of
// the `on` anchor under it, else 0 (the plane).
[[nodiscard]] Eigen::VectorXd resting_heights(const PoseBatch& poses, const Detections& detections,
                                              const Plans* plans);

}  // namespace gopla
