#include "gopla/stages/cost_term.hpp"
#include "gopla/types/resting_height.hpp"

namespace gopla {

CostBatch make_cost_batch(const PoseBatch& poses, const PlannerInputs& in) {
  return CostBatch{poses, resting_heights(poses, in.detections, in.plans)};
}

}  // namespace gopla
