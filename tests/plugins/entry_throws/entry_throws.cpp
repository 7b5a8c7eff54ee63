// Registers one plugin, then throws from the registration function: the
// loader must report the message and leave the registry untouched.
#include <stdexcept>

#include "gopla/kernel/plugin.hpp"
#include "gopla/stages/detector.hpp"

namespace {

class Doomed final : public gopla::Detector {
 public:
  explicit Doomed(const gopla::StageConfig& /*config*/) {}
  static gopla::PluginDescriptor describe() {
    return Detector::describe_kind("doomed", "1.0.0", "registered just before the entry throws");
  }
  gopla::Detections detect(const gopla::DetectorInputs& /*in*/, gopla::RunContext& /*ctx*/) override {
    return {};
  }
};

}  // namespace

GOPLA_PLUGIN_LIBRARY(registrar) {
  registrar.add<Doomed>();
  throw std::runtime_error("registration exploded");
}
