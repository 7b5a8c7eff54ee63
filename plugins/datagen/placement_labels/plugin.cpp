// Labeller `placement_labels`: one object of the scene becomes the one to
// place; the scene is rendered without it (Embree, Kinect-class depth noise),
// and its pose gives the plans, the 1-3-plan subsets, the per-point affordance
// labels on the 2048-point cloud, the 512-point object cloud and the
// instructions (datagen/labels.hpp). A scene with nothing placeable that has a
// visible anchor is rejected (InfeasibleError: the job is retried).
//
//   - id: label
//     kind: labeller
//     plugin: placement_labels
//     params: { gap_limit: 0.25, subsets: 3, depth_noise: true, printed_surfaces: false }
//
// printed_surfaces prints each object with its category's `printed` share
// (data/categories.yaml) before the rendering; the layout written records it.
#include "gopla/kernel/plugin.hpp"
#include "gopla/datagen/labels.hpp"
#include "gopla/datagen/stages.hpp"
#include "gopla/datagen/surface_prints.hpp"
#include "gopla/kernel/param_binding.hpp"

namespace gopla::plugins::placement_labels {

// The stage's parameters, each declared once (gopla/kernel/param_binding.hpp),
// bound straight to the labelling's options; their defaults are its defaults.
// Counts held as long or Eigen::Index are read as int and widened.
const ParamBindings<datagen::LabelOptions>& placement_labels_params() {
  using O = datagen::LabelOptions;
  static const auto bindings = [] {
    const O d;
    return ParamBindings<O>()
        .bind(&O::gap_limit, ParamSpec::real("gap_limit")
                                 .def(d.gap_limit)
                                 .range(0.01, 2)
                                 .describe("anchors at most this far from the object's footprint (m)"))
        .bind_with<int>(ParamSpec::integer("min_anchor_points")
                            .def(static_cast<int>(d.min_anchor_points))
                            .range(0, 100000)
                            .describe("anchors with fewer rendered points give no plan"),
                        [](O& o, int v) { o.min_anchor_points = v; })
        .bind(&O::distinct_anchors,
              ParamSpec::boolean("distinct_anchors")
                  .def(d.distinct_anchors)
                  .describe(
                      "only anchors an instruction can single out (not a bare 'the glass' among look-alike "
                      "glasses)"))
        .bind(&O::subset_count, ParamSpec::integer("subsets")
                                    .def(d.subset_count)
                                    .range(1, 20)
                                    .describe("plan subsets per sample"))
        .bind(&O::max_subset_size, ParamSpec::integer("max_subset_size")
                                       .def(d.max_subset_size)
                                       .range(1, 3)
                                       .describe("plans per subset"))
        .bind(&O::instructions_per_subset, ParamSpec::integer("instructions_per_subset")
                                               .def(d.instructions_per_subset)
                                               .range(0, 10)
                                               .describe("natural-language instructions per subset"))
        .bind_with<int>(ParamSpec::integer("scene_points")
                            .def(static_cast<int>(d.scene_points))
                            .range(64, 65536)
                            .describe("farthest-point sampled scene points"),
                        [](O& o, int v) { o.scene_points = v; })
        .bind_with<int>(ParamSpec::integer("object_points")
                            .def(static_cast<int>(d.object_points))
                            .range(16, 65536)
                            .describe("object surface samples"),
                        [](O& o, int v) { o.object_points = v; })
        .bind(&O::viewer_frame, ParamSpec::boolean("viewer_frame")
                                    .def(d.viewer_frame)
                                    .describe("relations as seen from the camera (else in the table frame)"))
        .bind_with<bool>(
            ParamSpec::boolean("depth_noise").def(true).describe("Kinect-class depth noise on the rendering"),
            [](O& o, bool v) {
              if (v) o.render.depth_noise = geometry::DepthNoiseOptions{};
            })
        .bind_with<int>(ParamSpec::integer("depth_noise_correlation")
                            .def(0)
                            .range(0, 16)
                            .describe("pixels: the axial depth error is shared over blocks of 2r+1 "
                                      "(the sensor's block matching; 0: independent per pixel)"),
                        [](O& o, int v) {
                          if (o.render.depth_noise) o.render.depth_noise->axial_correlation_px = v;
                        })
        .bind(&O::printed_surfaces,
              ParamSpec::boolean("printed_surfaces")
                  .def(d.printed_surfaces)
                  .describe("print each object with its category's `printed` share (packaging graphics)"))
        .bind_with<int>(
            ParamSpec::integer("render_threads")
                .def(1)
                .range(1, 64)
                .describe("threads of one rendering (gopla datagen --jobs runs samples in parallel)"),
            [](O& o, int v) { o.render.threads = v; });
  }();
  return bindings;
}

class PlacementLabeller final : public datagen::Labeller {
 public:
  explicit PlacementLabeller(const StageConfig& config)
      : id_(config.id),
        options_(placement_labels_params().read(config.params)),
        categories_(options_.printed_surfaces
                        ? geometry::CategoryTable::load(geometry::CategoryTable::default_file())
                        : geometry::CategoryTable()) {}

  static PluginDescriptor describe() {
    return placement_labels_params().declare(
        describe_kind("placement_labels", "1.0.0",
                      "object to place, RGB-D rendering, plans, affordance labels, clouds, instructions"));
  }

  datagen::GeneratedSample label(const datagen::GenerationJob& job, const datagen::GeneratedScene& scene,
                                 RunContext& /*ctx*/) override {
    datagen::GeneratedSample out;
    out.full_layout = scene.layout;
    if (options_.printed_surfaces)
      datagen::print_surfaces(out.full_layout, categories_, job.stream(datagen::salt_of(id_ + "/print")));
    try {
      out.sample = make_sample(out.full_layout, job.stream(datagen::salt_of(id_)), options_);
    } catch (const InputError& e) {
      throw InfeasibleError("no_sample", e.what());
    }
    out.history = scene.history;
    out.history.push_back({{"stage", id_},
                           {"plugin", "placement_labels"},
                           {"object", out.sample.object_id},
                           {"plans", out.sample.plans.size()}});
    out.refinement = scene.refinement;
    return out;
  }

 private:
  std::string id_;
  datagen::LabelOptions options_;
  geometry::CategoryTable categories_;
};

}  // namespace gopla::plugins::placement_labels

GOPLA_PLUGIN_LIBRARY(registrar) {
  registrar.add<gopla::plugins::placement_labels::PlacementLabeller>();
}
