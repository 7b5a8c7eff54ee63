// A second good library, placed in a folder beside a foreign .so so that a
// directory scan has something to load and something to skip.
#include "gopla/kernel/plugin.hpp"
#include "gopla/stages/detector.hpp"

namespace {

class Second final : public gopla::Detector {
 public:
  explicit Second(const gopla::StageConfig& /*config*/) {}
  static gopla::PluginDescriptor describe() {
    return Detector::describe_kind("second", "0.1.0", "finds nothing");
  }
  gopla::Detections detect(const gopla::DetectorInputs& /*in*/, gopla::RunContext& /*ctx*/) override {
    return {};
  }
};

}  // namespace

GOPLA_PLUGIN_LIBRARY(registrar) {
  registrar.add<Second>();
}
