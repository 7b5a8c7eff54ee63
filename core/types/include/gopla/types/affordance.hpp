// Per-point affordance maps of the mid level, on a set of scene points.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include "gopla/kernel/payload.hpp"

namespace gopla {

struct AffordanceField {
  Eigen::Matrix3Xd points;                // support frame, metres
  std::vector<Eigen::VectorXd> per_plan;  // one map per plan, values in [0, 1]
  Eigen::VectorXd composed;               // the fine composition, used by the guidance costs
  // The coarse map (distance activation to the k-means centres of the
  // high-affordance points), which planners draw hypotheses from; and those centres.
  Eigen::VectorXd coarse;
  Eigen::Matrix3Xd centers;

  [[nodiscard]] Eigen::Index size() const { return points.cols(); }
};

void gopla_payload_to_json(const AffordanceField& field, nlohmann::json& out);

GOPLA_PAYLOAD_TYPE(AffordanceField, "gopla.AffordanceField");

}  // namespace gopla
