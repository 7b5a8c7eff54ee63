// High level: turns the instruction into structured plans over the detections.
#pragma once

#include "gopla/kernel/stage.hpp"
#include "gopla/stages/kinds.hpp"
#include "gopla/types/detections.hpp"
#include "gopla/types/plans.hpp"
#include "gopla/types/request.hpp"

namespace gopla {

struct TranslatorInputs {
  const Request& request;
  const Detections& detections;
};

class Translator : public Stage {
 public:
  ~Translator() override;

  // In `request`, `detections`; out `plans`.
  static PluginDescriptor describe_kind(std::string name, std::string version, std::string doc);

  virtual Plans translate(const TranslatorInputs& in, RunContext& ctx) = 0;

 private:
  void run(StageIO& io, RunContext& ctx) final;
};

}  // namespace gopla
