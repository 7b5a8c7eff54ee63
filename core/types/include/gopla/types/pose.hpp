// Placement poses on the support plane.
#pragma once

#include <Eigen/Core>

namespace gopla {

struct Pose2 {
  double x = 0, y = 0, yaw = 0;  // support frame, metres / radians
};

// A batch of candidate poses, one row per pose: x, y, yaw.
struct PoseBatch {
  Eigen::Array<double, Eigen::Dynamic, 3> poses;

  [[nodiscard]] Eigen::Index size() const { return poses.rows(); }
  [[nodiscard]] Pose2 at(Eigen::Index i) const { return {poses(i, 0), poses(i, 1), poses(i, 2)}; }
};

}  // namespace gopla
