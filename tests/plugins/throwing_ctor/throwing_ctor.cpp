// Registers fine, but its objects cannot be built: the detector's and the cost
// term's constructors throw (`what` picks an InputError or a plain exception).
#include <stdexcept>

#include "gopla/kernel/plugin.hpp"
#include "gopla/stages/cost_term.hpp"
#include "gopla/stages/detector.hpp"

namespace {

class Throwing final : public gopla::Detector {
 public:
  explicit Throwing(const gopla::StageConfig& config) {
    if (config.params.get<std::string>("what") == "input") {
      throw gopla::InputError("the configuration makes no sense");
    }
    throw std::runtime_error("constructor exploded");
  }
  static gopla::PluginDescriptor describe() {
    return Detector::describe_kind("throwing", "1.0.0", "cannot be constructed")
        .param(gopla::ParamSpec::enumeration("what", {"error", "input"}).def("error"));
  }
  gopla::Detections detect(const gopla::DetectorInputs& /*in*/, gopla::RunContext& /*ctx*/) override {
    return {};
  }
};

class ThrowingCost final : public gopla::CostTerm {
 public:
  explicit ThrowingCost(const gopla::StageConfig& /*config*/) {
    throw std::runtime_error("cost constructor exploded");
  }
  static gopla::PluginDescriptor describe() {
    return CostTerm::describe_kind("throwing_cost", "1.0.0", "cannot be constructed");
  }
  void evaluate(const gopla::CostBatch& /*batch*/, gopla::CostOutput& /*out*/) override {}
};

}  // namespace

GOPLA_PLUGIN_LIBRARY(registrar) {
  registrar.add<Throwing>();
  registrar.add<ThrowingCost>();
}
