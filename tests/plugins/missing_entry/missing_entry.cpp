// Built like a plugin and full of plugin code, but without GOPLA_PLUGIN_LIBRARY:
// the loader must refuse it by name instead of guessing.
#include "gopla/stages/detector.hpp"

namespace {

class Orphan final : public gopla::Detector {
 public:
  explicit Orphan(const gopla::StageConfig& /*config*/) {}
  gopla::Detections detect(const gopla::DetectorInputs& /*in*/, gopla::RunContext& /*ctx*/) override {
    return {};
  }
};

}  // namespace

// Exported so that the library has symbols of its own, just not the gopla ones.
extern "C" __attribute__((visibility("default"))) void* gopla_test_make_orphan() {
  return new Orphan(gopla::StageConfig{});
}
