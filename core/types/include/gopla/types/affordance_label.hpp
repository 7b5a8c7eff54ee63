// The label of a point near a placement target (DESIGN §7): 1 at the target,
// falling as 1 − min(d^0.95, R)/R with d and R in millimetres, 0 from about R
// away. One function for both sides of the learned mapper: the generator's
// training labels (gopla/datagen/labels.hpp) and the runtime maps it is
// compared with (gopla/placement/affordance_maps.hpp), so the two cannot drift.
#pragma once

#include <Eigen/Core>

namespace gopla {

inline constexpr double kAffordanceRadius = 0.2;     // R, metres
inline constexpr double kAffordanceExponent = 0.95;  // of d in millimetres

// The label at `distance_m` metres (a negative distance counts as 0).
[[nodiscard]] double affordance_label(double distance_m, double radius_m = kAffordanceRadius,
                                      double exponent = kAffordanceExponent);

// The label of every point (metres) around `target`.
[[nodiscard]] Eigen::VectorXd affordance_labels(const Eigen::Matrix3Xf& points, const Eigen::Vector3d& target,
                                                double radius_m = kAffordanceRadius,
                                                double exponent = kAffordanceExponent);

}  // namespace gopla
