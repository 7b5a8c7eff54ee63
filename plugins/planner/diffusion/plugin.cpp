// Planner `diffusion`: the learned low level g_act of the paper (§III-D;
// gopla::nn::PoseDiffusionModel). `hypotheses` poses are denoised together in
// `steps` strided (DDIM) steps, conditioned on the object's points, points
// drawn from the coarse affordance map and the fine map; with `guidance`, each
// step's predicted poses are moved down the gradient of this planner's cost
// terms (reconstruction guidance, eq. 4: the paper's J = λa·J_afford +
// λc·J_collide are the `affordance` and `tsdf_collision` entries with their
// weights). The final poses are scored once more by the cost terms, ranked,
// and the first that passes the exact collision check is returned (with
// `exact_check: false`, the best-ranked one, unchecked: the paper's planner).
//
//   - id: plan
//     kind: planner
//     plugin: diffusion
//     params: { checkpoint: models/planner.pt, hypotheses: 80, steps: 10, guidance: true }
//     costs:
//       - { plugin: affordance, weight: 500 }
//       - { plugin: tsdf_collision, weight: 1000 }
#include <exception>
#include <numbers>
#include <random>
#include <string>

#include "gopla/kernel/param_binding.hpp"
#include "gopla/kernel/plugin.hpp"
#include "gopla/nn/pose_diffusion.hpp"
#include "gopla/nn/threads.hpp"
#include "gopla/placement/learned_checkpoint.hpp"
#include "gopla/placement/object_source.hpp"
#include "gopla/placement/planner_support.hpp"
#include "gopla/stages/planner.hpp"
#include "gopla/types/rng.hpp"

namespace gopla::plugins::diffusion {

namespace {

nn::PoseDiffusionModel load_planner(const std::string& checkpoint) {
  const std::filesystem::path file = placement::resolve_checkpoint(checkpoint, "diffusion", "planner");
  try {
    return nn::PoseDiffusionModel::load(file);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError("diffusion: cannot load the checkpoint " + file.string() + ": " + e.what());
  }
}

// Each pose moved by a Gaussian of `sigma` metres in x and y, its yaw drawn
// uniformly (deterministic from `seed`).
void scatter(PoseBatch& poses, double sigma, std::uint64_t seed) {
  Rng random(seed);
  for (Eigen::Index i = 0; i < poses.size(); ++i) {
    poses.poses(i, 0) += random.normal(0.0, sigma);
    poses.poses(i, 1) += random.normal(0.0, sigma);
    poses.poses(i, 2) = random.uniform(-std::numbers::pi, std::numbers::pi);
  }
}

}  // namespace

// The planner's parameters, each declared once (gopla/kernel/param_binding.hpp).
struct DiffusionOptions {
  std::string checkpoint;
  int threads = 0;
  bool guidance = true;
  nn::SamplingOptions sampling;  // hypotheses, steps, guidance_scale, max_shift, eta, seed (the planner's)
  int refine = 0;
  int rounds = 1;
  double spread = 0;
  placement::RefineOptions refinement;
  placement::CheckParams check;
};

const ParamBindings<DiffusionOptions>& diffusion_params() {
  using O = DiffusionOptions;
  static const auto bindings =
      ParamBindings<O>()
          .bind(&O::checkpoint, ParamSpec::string("checkpoint")
                                    .def(std::string("models/planner.pt"))
                                    .describe("checkpoint of `gopla train planner`; relative: the current "
                                              "directory, $GOPLA_MODELS_DIR, then the source tree"))
          .bind_with<int>(
              ParamSpec::integer("hypotheses").def(80).range(1, 100000).describe("poses sampled (paper: 80)"),
              [](O& o, int v) { o.sampling.hypotheses = v; })
          .bind(&O::threads, ParamSpec::integer("threads").def(1).range(0, 256).describe(
                                 "libtorch threads of this process (0: leave them; one ran these layers "
                                 "fastest on 2 cores)"))
          .bind_with<int>(
              ParamSpec::integer("steps").def(10).range(1, 10000).describe(
                  "denoising steps at inference (strided, DDIM), at most the checkpoint's training steps"),
              [](O& o, int v) { o.sampling.steps = v; })
          .bind(&O::guidance,
                ParamSpec::boolean("guidance")
                    .def(true)
                    .describe("steer every step by the cost terms' gradient; false: the ablation V4"))
          .bind_with<double>(ParamSpec::real("guidance_scale")
                                 .def(1.0)
                                 .range(0.0, 1e6)
                                 .describe("multiplies the step's variance times the cost gradient"),
                             [](O& o, double v) { o.sampling.guidance_scale = v; })
          .bind_with<double>(
              ParamSpec::real("max_shift")
                  .def(0.05)
                  .range(0.0, 10.0)
                  .describe("one step's guidance moves a pose at most this far (m; 0: no cap)"),
              [](O& o, double v) { o.sampling.max_shift = v; })
          .bind_with<double>(
              ParamSpec::real("eta").def(0.0).range(0.0, 1.0).describe(
                  "noise of each strided step (DDIM's eta): 0 deterministic, 1 ancestral (more diverse "
                  "hypotheses)"),
              [](O& o, double v) { o.sampling.eta = v; })
          .bind(&O::refine, ParamSpec::integer("refine").def(16).range(0, 100000).describe(
                                "best sampled poses refined by NLopt on the cost terms afterwards (0: none, "
                                "the paper's planner)"))
          .bind(&O::rounds,
                ParamSpec::integer("rounds").def(3).range(1, 10).describe(
                    "rounds while no candidate is free (or, preferring plans that hold, the chosen pose "
                    "misses one): round r adds the hypotheses scattered by r x spread"))
          .bind(&O::spread,
                ParamSpec::real("spread").def(0.05).range(0.0, 1.0).describe(
                    "metres: the scatter of a later round's copies (x and y; the yaw is drawn anew)"))
          .include(&O::refinement, placement::refinement_params())
          .include(&O::check, placement::check_params())
          .bind_with<bool>(placement::satisfying_search_spec(),
                           [](O& o, bool v) { o.check.satisfying_search = v; })
          .bind_with<int>(ParamSpec::integer("seed")
                              .def(0)
                              .range(0, 1 << 30)
                              .describe("seed of the initial noise and of the affordance points drawn"),
                          [](O& o, int v) { o.sampling.seed = static_cast<std::uint64_t>(v); });
  return bindings;
}

class DiffusionPlanner final : public Planner {
 public:
  explicit DiffusionPlanner(const StageConfig& config)
      : DiffusionPlanner(config, diffusion_params().read(config.params)) {}

  static PluginDescriptor describe() {
    PluginDescriptor d = diffusion_params().declare(
        describe_kind("diffusion", "1.0.0",
                      "learned pose diffusion (paper §III-D), guided by the cost terms, exact validation"));
    // Without plans (V1: no translator) the poses rest on the support.
    d.optional_input("plans");
    return d;
  }

  Placement plan(const PlannerInputs& in, CostSet& costs, RunContext& ctx) override {
    if (in.affordance == nullptr || in.affordance->size() == 0)
      throw InputError("diffusion: no affordance map");
    const AffordanceField& field = *in.affordance;
    if (field.composed.size() != field.size())
      throw InputError("diffusion: the affordance field has no fine (composed) map");
    if (auto early = placement::infeasible_before_search(in)) return *early;

    nn::PoseCondition condition;
    condition.scene_points = field.points.cast<float>();
    condition.fine = field.composed.cast<float>();
    condition.coarse = (field.coarse.size() == field.size() ? field.coarse : field.composed).cast<float>();
    condition.object_points =
        placement::object_points(*placement::object_model_for(in.request), model_.config().object_points);
    condition.seed = seed_;

    nn::PoseGuidance guide;
    if (guidance_ && !costs.empty()) {
      guide = [&costs, &ctx](const PoseBatch& poses, Eigen::ArrayXd& cost,
                             Eigen::Array<double, Eigen::Dynamic, 3>& gradient) {
        ctx.check();
        costs.evaluate(poses, cost, &gradient);
      };
    }
    nn::SampledPoses sampled = model_.sample(condition, sampling_, guide);
    ctx.check();
    // A trained model gives its hypotheses little spread: when none of them is
    // free, later rounds add copies scattered around them (x, y by `spread`
    // times the round, yaw drawn anew), refined and checked with the rest.
    Placement placement;
    PoseBatch pool;
    pool.poses.resize(0, 3);
    for (int round = 0; round < rounds_; ++round) {
      PoseBatch drawn = sampled.poses;
      if (round > 0) scatter(drawn, spread_ * round, seed_ + 7919ULL * static_cast<std::uint64_t>(round));
      if (refine_ > 0 && !costs.empty()) placement::refine_best(drawn, costs, in, refine_, refinement_, 0.05);
      ctx.check();
      placement = Placement();
      placement.candidates = placement::pool_and_rank(pool, drawn, costs);
      placement::finish_placement(placement, in, check_.validation, check_.keep, check_.exact_check);
      if (!placement::another_round_may_help(placement, check_)) break;
    }
    placement::search_where_plans_hold(placement, pool, in, costs, check_);
    return placement;
  }

 private:
  DiffusionPlanner(const StageConfig& config, const DiffusionOptions& o)
      : Planner(config),
        model_(load_planner(o.checkpoint)),
        guidance_(o.guidance),
        check_(o.check),
        refinement_(o.refinement),
        seed_(o.sampling.seed),
        sampling_(o.sampling),
        refine_(o.refine),
        rounds_(o.rounds),
        spread_(o.spread) {
    nn::set_torch_threads(o.threads);
    if (sampling_.steps > model_.config().steps) {
      throw InputError("diffusion: steps " + std::to_string(sampling_.steps) + " exceeds the " +
                       std::to_string(model_.config().steps) +
                       " diffusion steps the checkpoint was trained with");
    }
  }

  nn::PoseDiffusionModel model_;
  bool guidance_;
  placement::CheckParams check_;
  placement::RefineOptions refinement_;
  std::uint64_t seed_;
  nn::SamplingOptions sampling_;
  int refine_ = 0, rounds_ = 1;
  double spread_ = 0.05;
};

}  // namespace gopla::plugins::diffusion

GOPLA_PLUGIN_LIBRARY(registrar) {
  registrar.add<gopla::plugins::diffusion::DiffusionPlanner>();
}
