// Detector: the ground-truth instances of a labelled RGB-D scene (a scene
// directory with instances.png, or an organized PCD with a label field, such
// as the mOSD frames), one detection per instance.
//
//   - id: detect
//     kind: detector
//     plugin: gt_instances
//     params:
//       min_points: 30        # smaller instances are dropped (and cleared from the masks)
//       mosd_labels: true     # PCD labels 1-9 = table, 10k..10k+9 = instance k
//       below: 0.02           # m: points further under the plane stay out of footprints
//       objects: names.yaml   # optional: class names (objects.yaml layout)
//
// Class names: the request's `objects` if set, else the `objects` parameter,
// else objects.yaml beside the scene; instances without one are "object".
#include <cstdint>
#include <filesystem>
#include <string>

#include "gopla/detectors/detections_from_scene.hpp"
#include "gopla/geometry/scene_io.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/kernel/param_binding.hpp"
#include "gopla/kernel/plugin.hpp"
#include "gopla/stages/detector.hpp"
#include "gopla/types/scene.hpp"

namespace gopla::plugins::gt_instances {

namespace {

// The detector's parameters, each declared once (gopla/kernel/param_binding.hpp).
struct GtInstancesOptions {
  std::int64_t min_points = 0;
  bool mosd_labels = false;
  double below = 0;
  std::filesystem::path objects;  // empty: objects.yaml beside the scene
};

const ParamBindings<GtInstancesOptions>& gt_instances_params() {
  using O = GtInstancesOptions;
  static const auto bindings =
      ParamBindings<O>()
          .bind(&O::min_points, ParamSpec::integer("min_points")
                                    .def(30)
                                    .range(1, 1e7)
                                    .describe("instances with fewer scene points are not detections (and are "
                                              "cleared from the masks)"))
          .bind(
              &O::mosd_labels,
              ParamSpec::boolean("mosd_labels")
                  .def(true)
                  .describe("PCD labels in the mOSD scheme (1-9 the table, label / 10 the instance); false: "
                            "label = instance id"))
          .bind(&O::below,
                ParamSpec::real("below").def(0.02).range(0.0, 1.0).describe(
                    "points more than this (m) under the support plane are left out of the footprints"))
          .bind(&O::objects, ParamSpec::path("objects").describe(
                                 "class names (objects.yaml layout: id: class, or keyed by "
                                 "scene name) when the request names none"));
  return bindings;
}

class GtInstancesDetector final : public Detector {
 public:
  explicit GtInstancesDetector(const StageConfig& config)
      : GtInstancesDetector(gt_instances_params().read(config.params)) {}

  static PluginDescriptor describe() {
    return gt_instances_params().declare(describe_kind(
        "gt_instances", "1.0.0", "one detection per labelled instance of an RGB-D scene (ground truth)"));
  }

  Detections detect(const DetectorInputs& in, RunContext& ctx) override {
    if (in.request.scene.empty() && !in.request.frame)
      throw InputError("gt_instances: the request names no scene");
    geometry::SceneReadOptions read;
    // The request's names, else the frame's own, else the pipeline's default.
    const bool frame_names = in.request.frame && !in.request.frame->classes.empty();
    read.objects_file = !in.request.objects.empty() ? in.request.objects
                        : frame_names               ? std::filesystem::path()
                                                    : objects_;
    read.mosd_labels = mosd_labels_;
    read.fit_support = true;
    Scene scene = geometry::read_request_scene(in.request, read);
    if (!scene.cloud.has_instance()) {
      throw InputError(scene.source +
                       ": the scene carries no instance labels (gt_instances needs them; "
                       "euclidean_clusters segments unlabelled scenes)");
    }
    ctx.check();
    return detectors::detections_from_scene(std::move(scene), options_);
  }

 private:
  explicit GtInstancesDetector(const GtInstancesOptions& o)
      : mosd_labels_(o.mosd_labels), objects_(o.objects) {
    options_.min_points = o.min_points;
    options_.below = o.below;
  }

  detectors::DetectionOptions options_;
  bool mosd_labels_;
  std::filesystem::path objects_;
};

}  // namespace

}  // namespace gopla::plugins::gt_instances

GOPLA_PLUGIN_LIBRARY(registrar) {
  registrar.add<gopla::plugins::gt_instances::GtInstancesDetector>();
}
