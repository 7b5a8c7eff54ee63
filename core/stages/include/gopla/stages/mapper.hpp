// Mid level: turns each plan into a per-point affordance map and composes them.
#pragma once

#include "gopla/kernel/stage.hpp"
#include "gopla/stages/kinds.hpp"
#include "gopla/types/affordance.hpp"
#include "gopla/types/detections.hpp"
#include "gopla/types/plans.hpp"
#include "gopla/types/request.hpp"

namespace gopla {

struct MapperInputs {
  const Request& request;
  const Detections& detections;
  const Plans* plans;  // null only if the plugin made `plans` optional
};

class Mapper : public Stage {
 public:
  ~Mapper() override;

  // In `request`, `detections`, `plans`; out `affordance`.
  static PluginDescriptor describe_kind(std::string name, std::string version, std::string doc);

  virtual AffordanceField map(const MapperInputs& in, RunContext& ctx) = 0;

 private:
  void run(StageIO& io, RunContext& ctx) final;
};

}  // namespace gopla
