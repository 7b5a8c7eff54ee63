// A differentiable cost over a batch of candidate poses (Nav2-critic style).
// Terms are configured under a planner's `costs:`; each gets `weight` and
// `enabled` from the YAML, handled by CostSet, not by the term.
#pragma once

#include <Eigen/Core>

#include "gopla/kernel/stage.hpp"
#include "gopla/stages/kinds.hpp"
#include "gopla/types/affordance.hpp"
#include "gopla/types/detections.hpp"
#include "gopla/types/plans.hpp"
#include "gopla/types/pose.hpp"
#include "gopla/types/request.hpp"

namespace gopla {

// What a planner knows when it plans; cost terms see the same.
struct PlannerInputs {
  const Request& request;
  const Detections& detections;
  const Plans* plans;                 // null if not connected
  const AffordanceField* affordance;  // null if not connected
};

// A batch of poses to score and what several terms need about each pose,
// computed once per batch by CostSet rather than by every term.
struct CostBatch {
  const PoseBatch& poses;
  // Height of the object frame above the support plane per pose: the top of
  // the `on` anchor under it, else 0 (resting_heights, gopla/types/resting_height.hpp).
  Eigen::VectorXd resting_height;

  [[nodiscard]] Eigen::Index size() const { return poses.size(); }
};

// The batch CostSet hands its terms, for the inputs the terms were prepared
// with; for calling a term outside a CostSet (tests). `poses` must outlive it.
[[nodiscard]] CostBatch make_cost_batch(const PoseBatch& poses, const PlannerInputs& in);

// Where a term writes: unweighted cost per pose and, if `gradient` is not
// null, d cost / d (x, y, yaw) per pose. Both arrive zeroed.
struct CostOutput {
  Eigen::ArrayXd& cost;
  Eigen::Array<double, Eigen::Dynamic, 3>* gradient;
};

class CostTerm : public PluginObject {
 public:
  ~CostTerm() override;

  static PluginDescriptor describe_kind(std::string name, std::string version, std::string doc);

  // Called once per planning call, before any evaluate(): precompute here.
  virtual void prepare(const PlannerInputs& in, RunContext& ctx);

  // Must not keep references to `batch` past the call.
  virtual void evaluate(const CostBatch& batch, CostOutput& out) = 0;
};

}  // namespace gopla
