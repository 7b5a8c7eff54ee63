// Perception: proposes the anchor objects of the scene.
#pragma once

#include "gopla/kernel/stage.hpp"
#include "gopla/stages/kinds.hpp"
#include "gopla/types/detections.hpp"
#include "gopla/types/request.hpp"

namespace gopla {

struct DetectorInputs {
  const Request& request;
};

class Detector : public Stage {
 public:
  ~Detector() override;

  // Descriptor with the detector's ports: in `request`, out `detections`.
  static PluginDescriptor describe_kind(std::string name, std::string version, std::string doc);

  virtual Detections detect(const DetectorInputs& in, RunContext& ctx) = 0;

 private:
  void run(StageIO& io, RunContext& ctx) final;
};

}  // namespace gopla
