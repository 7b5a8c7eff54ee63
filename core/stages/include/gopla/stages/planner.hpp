// Low level: turns the affordance map and the object into ranked poses.
#pragma once

#include "gopla/kernel/stage.hpp"
#include "gopla/stages/cost_set.hpp"
#include "gopla/stages/cost_term.hpp"
#include "gopla/stages/kinds.hpp"
#include "gopla/types/placement.hpp"

namespace gopla {

class Planner : public Stage {
 public:
  explicit Planner(const StageConfig& config) : costs_(config.costs) {}
  ~Planner() override;

  // In `request`, `detections`, `plans`, `affordance`; out `placement`; accepts costs.
  static PluginDescriptor describe_kind(std::string name, std::string version, std::string doc);

  // `costs` are the terms configured under this stage, already prepared.
  virtual Placement plan(const PlannerInputs& in, CostSet& costs, RunContext& ctx) = 0;

 private:
  void run(StageIO& io, RunContext& ctx) final;
  CostSet costs_;
};

}  // namespace gopla
