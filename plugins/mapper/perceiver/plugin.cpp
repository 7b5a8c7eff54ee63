// Mapper `perceiver`: the learned spatial mapper g_aff of the paper (§III-B,
// eq. 1; gopla::nn::AffordanceModel). For each plan, the network reads the
// scene points relative to the plan's anchor (its footprint box, category and
// the relation) and decodes one affordance in [0, 1] per point; then the same
// composition as `relation_field`: the fine map (guidance) and the coarse map
// (k-means centres, hypotheses). The checkpoint is loaded once, when the
// pipeline is loaded (a missing or wrong one fails there, not in a run).
// A checkpoint trained with `condition: instruction` (the paper's V1
// ablation, no translator) maps the request's raw instruction instead: one
// map, the detected objects' categories on the scene points; no plans needed.
//
//   - id: map
//     kind: mapper
//     plugin: perceiver
//     params: { checkpoint: models/mapper.pt, points: 2048, clusters: 2 }
#include <algorithm>
#include <cstddef>
#include <exception>
#include <string>
#include <utility>
#include <vector>

#include "gopla/kernel/param_binding.hpp"
#include "gopla/kernel/plugin.hpp"
#include "gopla/nn/affordance_model.hpp"
#include "gopla/nn/features.hpp"
#include "gopla/nn/threads.hpp"
#include "gopla/placement/affordance_maps.hpp"
#include "gopla/placement/learned_checkpoint.hpp"
#include "gopla/placement/object_source.hpp"
#include "gopla/placement/placement_geometry.hpp"
#include "gopla/stages/mapper.hpp"
#include "gopla/types/scene.hpp"

namespace gopla::plugins::perceiver {

namespace {

nn::AffordanceModel load_mapper(const std::string& checkpoint) {
  const std::filesystem::path file = placement::resolve_checkpoint(checkpoint, "perceiver", "mapper");
  try {
    return nn::AffordanceModel::load(file);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError("perceiver: cannot load the checkpoint " + file.string() + ": " + e.what());
  }
}

nn::AnchorQuery anchor_query(const Detection& anchor, Relation relation) {
  nn::AnchorQuery q;
  q.center = anchor.center.cast<float>();
  q.size = anchor.size.cast<float>();
  q.yaw = static_cast<float>(anchor.yaw);
  q.category = anchor.class_name;
  q.relation = relation;
  return q;
}

}  // namespace

// The mapper's parameters, each declared once (gopla/kernel/param_binding.hpp);
// the coarse-map group sits where it always stood in the listing.
struct PerceiverOptions {
  std::string checkpoint;
  int threads = 0;
  int points = 0;
  int max_plans = 0;
  placement::CoarseOptions coarse;
  placement::SceneSampling sampling;
};

const ParamBindings<PerceiverOptions>& perceiver_params() {
  using O = PerceiverOptions;
  static const auto bindings = placement::with_scene_sampling(
      ParamBindings<O>()
          .bind(&O::checkpoint, ParamSpec::string("checkpoint")
                                    .def(std::string("models/mapper.pt"))
                                    .describe("checkpoint of `gopla train mapper`; relative: the current "
                                              "directory, $GOPLA_MODELS_DIR, then the source tree"))
          .bind(&O::threads, ParamSpec::integer("threads").def(1).range(0, 256).describe(
                                 "libtorch threads of this process (0: leave them; one ran these layers "
                                 "fastest on 2 cores)"))
          .bind(&O::points, ParamSpec::integer("points")
                                .def(2048)
                                .range(16, 1 << 20)
                                .describe("scene points (farthest-point sampled)"))
          .bind(&O::max_plans,
                ParamSpec::integer("max_plans")
                    .def(0)
                    .range(0, 1000)
                    .describe("plans mapped, in order (0: all; 1: the single-plan ablation V2)"))
          .include(&O::coarse, placement::coarse_params()));
  return bindings;
}

class PerceiverMapper final : public Mapper {
 public:
  explicit PerceiverMapper(const StageConfig& config)
      : PerceiverMapper(perceiver_params().read(config.params)) {}

  static PluginDescriptor describe() {
    PluginDescriptor d = perceiver_params().declare(
        describe_kind("perceiver", "1.0.0",
                      "learned affordance (PointNet++ and two Perceivers, paper eq. 1) per plan, composed "
                      "fine and coarse; a checkpoint conditioned on the instruction (V1) maps the raw "
                      "instruction without plans"));
    d.optional_input("plans");  // not read by an instruction-conditioned checkpoint
    return d;
  }

  AffordanceField map(const MapperInputs& in, RunContext& ctx) override {
    const bool by_instruction = model_.config().by_instruction();
    if (by_instruction && in.request.instruction.empty())
      throw InputError("perceiver: the request has no instruction (the checkpoint maps instructions)");
    if (!by_instruction && (in.plans == nullptr || in.plans->items.empty()))
      throw InputError("perceiver: no plan to map");
    const Scene& scene = placement::scene_of(in.detections, "perceiver");
    AffordanceField field;
    field.points = placement::workspace_points(scene, in.detections, options_.points, options_.sampling);
    ctx.check();

    nn::AffordanceQuery query;
    query.points = field.points.cast<float>();
    query.object_size = placement::object_model_for(in.request)->size();
    if (by_instruction) {
      query.instruction = in.request.instruction;
      for (const Detection& d : in.detections.items) query.objects.push_back(anchor_query(d, Relation::On));
    } else {
      add_plans(in, query);
    }
    const std::vector<Eigen::VectorXf> maps = model_.predict(query);
    const std::size_t expected = by_instruction ? 1 : query.plans.size();
    if (maps.size() != expected) {
      throw Error("perceiver: the model gave " + std::to_string(maps.size()) + " maps, expected " +
                  std::to_string(expected));
    }
    ctx.check();
    for (const Eigen::VectorXf& m : maps) {
      if (m.size() != field.size()) {
        throw Error("perceiver: the model gave a map of " + std::to_string(m.size()) + " values for " +
                    std::to_string(field.size()) + " points");
      }
      field.per_plan.emplace_back(m.cast<double>());
    }
    field.composed = placement::compose_fine(field.per_plan);
    placement::CoarseMap coarse = compose_coarse(field.points, field.composed, options_.coarse);
    field.coarse = std::move(coarse.values);
    field.centers = std::move(coarse.centers);
    return field;
  }

 private:
  // The first max_plans plans, each with its anchor's box (InfeasibleError
  // when an anchor is not among the detections).
  void add_plans(const MapperInputs& in, nn::AffordanceQuery& query) const {
    const std::size_t count = options_.max_plans > 0 ? std::min(in.plans->items.size(),
                                                                static_cast<std::size_t>(options_.max_plans))
                                                     : in.plans->items.size();
    for (std::size_t k = 0; k < count; ++k) {
      const Plan& plan = in.plans->items[k];
      const Detection* anchor = in.detections.find(plan.anchor_id);
      if (anchor == nullptr) {
        throw InfeasibleError("anchor_not_found", "perceiver: plan anchor " + std::to_string(plan.anchor_id) +
                                                      " is not detected");
      }
      query.plans.push_back(anchor_query(*anchor, plan.relation));
    }
  }

  explicit PerceiverMapper(PerceiverOptions options)
      : options_(std::move(options)), model_(load_mapper(options_.checkpoint)) {
    nn::set_torch_threads(options_.threads);
  }

  PerceiverOptions options_;
  nn::AffordanceModel model_;
};

}  // namespace gopla::plugins::perceiver

GOPLA_PLUGIN_LIBRARY(registrar) {
  registrar.add<gopla::plugins::perceiver::PerceiverMapper>();
}
