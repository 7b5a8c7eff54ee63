// The learned planner (pose_diffusion.hpp): configuration, checkpoints and
// guided DDIM sampling with x0-prediction.
#include "gopla/nn/pose_diffusion.hpp"

#include <cmath>
#include <optional>

#include "checkpoint_io.hpp"
#include "config_json.hpp"
#include "model_impls.hpp"

namespace gopla::nn {

nlohmann::json PoseDiffusionConfig::to_json() const {
  return {{"object_points", object_points},
          {"object_centers", object_centers},
          {"object_neighbours", object_neighbours},
          {"affordance_points", affordance_points},
          {"scene_neighbours", scene_neighbours},
          {"width", width},
          {"blocks", blocks},
          {"steps", steps}};
}

PoseDiffusionConfig PoseDiffusionConfig::from_json(const nlohmann::json& j) {
  const std::string what = "planner config";
  reject_unknown(j,
                 {"object_points", "object_centers", "object_neighbours", "affordance_points",
                  "scene_neighbours", "width", "blocks", "steps"},
                 what);
  PoseDiffusionConfig c;
  read_field(j, "object_points", c.object_points, what);
  read_field(j, "object_centers", c.object_centers, what);
  read_field(j, "object_neighbours", c.object_neighbours, what);
  read_field(j, "affordance_points", c.affordance_points, what);
  read_field(j, "scene_neighbours", c.scene_neighbours, what);
  read_field(j, "width", c.width, what);
  read_field(j, "blocks", c.blocks, what);
  read_field(j, "steps", c.steps, what);
  return c;
}

PoseDiffusionModel::Impl::Impl(const PoseDiffusionConfig& c, std::uint64_t seed)
    : config(c), schedule(c.steps) {
  torch::manual_seed(seed);
  net = PoseNet(config);
}

namespace {

torch::Tensor gaussian(int64_t rows, int64_t cols, std::uint64_t seed) {
  GaussianSource source(seed);
  torch::Tensor out = torch::empty({1, rows, cols}, torch::kFloat32);
  float* p = out.data_ptr<float>();
  for (int64_t i = 0; i < rows * cols; ++i) p[i] = static_cast<float>(source.next());
  return out;
}

// Normalised 4-vectors [1, H, 4] -> poses in metres and radians.
PoseBatch to_poses(const torch::Tensor& x, const Eigen::Vector3f& frame) {
  const torch::Tensor c = x.squeeze(0).contiguous();
  const float* p = c.data_ptr<float>();
  PoseBatch poses;
  poses.poses.resize(c.size(0), 3);
  for (int64_t i = 0; i < c.size(0); ++i) {
    poses.poses(i, 0) = p[4 * i] * frame.z() + frame.x();
    poses.poses(i, 1) = p[4 * i + 1] * frame.z() + frame.y();
    poses.poses(i, 2) = std::atan2(p[4 * i + 3], p[4 * i + 2]);
  }
  return poses;
}

}  // namespace

SampledPoses PoseDiffusionModel::Impl::sample(const PoseCondition& condition, const SamplingOptions& options,
                                              const PoseGuidance& guidance) {
  if (condition.scene_points.cols() == 0) throw InputError("diffusion planner: no scene points");
  if (condition.fine.size() != condition.scene_points.cols() ||
      condition.coarse.size() != condition.scene_points.cols())
    throw InputError("diffusion planner: the affordance maps and the scene points differ in size");
  if (condition.object_points.cols() == 0) throw InputError("diffusion planner: the object has no points");
  net->eval();
  const PoseExample example = pose_example(condition.scene_points, condition.fine, condition.coarse,
                                           condition.object_points, config, condition.seed);
  const PoseBatchTensors batch = collate(std::vector<const PoseExample*>{&example});
  const Eigen::Vector3f frame(example.frame[0].item<float>(), example.frame[1].item<float>(),
                              example.frame[2].item<float>());
  torch::Tensor z_c;
  {
    torch::NoGradGuard no_grad;
    z_c = net->condition(batch);
  }
  const int64_t h = options.hypotheses;
  torch::Tensor x = gaussian(h, 4, options.seed);
  const std::vector<int> steps = schedule.strided(options.steps);
  SampledPoses out;
  torch::Tensor x0;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const int t = steps[i], t_prev = i + 1 < steps.size() ? steps[i + 1] : 0;
    const double ab = schedule.alpha_bar(t), ab_prev = schedule.alpha_bar(t_prev);
    const torch::Tensor time = torch::full({1, h}, static_cast<float>(t) / static_cast<float>(config.steps));
    const torch::Tensor x_t = x.detach().set_requires_grad(static_cast<bool>(guidance));
    {
      std::optional<torch::NoGradGuard> no_grad;
      if (!guidance) no_grad.emplace();
      x0 = net->denoise(x_t, net->spatial(x_t, batch), time, z_c);
    }
    if (guidance) {
      // Reconstruction guidance: J on the predicted poses, its gradient carried
      // back to x_t through the network, scaled by the step's variance 1 - ᾱ_t.
      const PoseBatch poses = to_poses(x0.detach(), frame);
      Eigen::ArrayXd cost = Eigen::ArrayXd::Zero(h);
      Eigen::Array<double, Eigen::Dynamic, 3> gradient = Eigen::Array<double, Eigen::Dynamic, 3>::Zero(h, 3);
      guidance(poses, cost, gradient);
      torch::Tensor g = torch::zeros({1, h, 4});
      const torch::Tensor xc = x0.detach().contiguous();
      const float* xp = xc.data_ptr<float>();
      float* gp = g.data_ptr<float>();
      for (int64_t k = 0; k < h; ++k) {
        // yaw = atan2(s, c): dyaw/dc = -s / r², dyaw/ds = c / r².
        const float c = xp[4 * k + 2], s = xp[4 * k + 3];
        const float r2 = std::max(c * c + s * s, 1e-6F);
        const auto dyaw = static_cast<float>(gradient(k, 2));
        gp[4 * k] = static_cast<float>(gradient(k, 0)) * frame.z();
        gp[4 * k + 1] = static_cast<float>(gradient(k, 1)) * frame.z();
        gp[4 * k + 2] = dyaw * -s / r2;
        gp[4 * k + 3] = dyaw * c / r2;
      }
      const torch::Tensor g_xt = torch::autograd::grad({x0}, {x_t}, {g})[0];
      torch::Tensor shift = -options.guidance_scale * (1 - ab) * g_xt;
      if (options.max_shift > 0) {
        // One step moves a pose at most max_shift metres (xy in the frame's units).
        const double cap = options.max_shift / frame.z();
        const torch::Tensor norm = shift.norm(2, -1, true).clamp_min(1e-12);
        shift = shift * torch::clamp_max(cap / norm, 1.0);
      }
      x0 = x0.detach() + shift;
      ++out.guided_steps;
    }
    x0 = x0.detach();
    x0.narrow(-1, 0, 2).clamp_(-1.5, 1.5);
    const torch::Tensor eps = (x_t.detach() - std::sqrt(ab) * x0) / std::sqrt(1 - ab);
    // DDIM step; with eta > 0 part of the noise is drawn afresh (eta = 1: DDPM's posterior variance).
    const double sigma =
        options.eta * std::sqrt((1 - ab_prev) / (1 - ab)) * std::sqrt(std::max(0.0, 1 - ab / ab_prev));
    x = std::sqrt(ab_prev) * x0 + std::sqrt(std::max(0.0, 1 - ab_prev - sigma * sigma)) * eps;
    if (sigma > 0) x = x + sigma * gaussian(h, 4, options.seed + 1 + i);
  }
  out.poses = to_poses(x0, frame);
  return out;
}

PoseDiffusionModel::PoseDiffusionModel(const PoseDiffusionConfig& config, std::uint64_t seed)
    : impl_(std::make_unique<Impl>(config, seed)) {}
PoseDiffusionModel::~PoseDiffusionModel() = default;
PoseDiffusionModel::PoseDiffusionModel(PoseDiffusionModel&&) noexcept = default;
PoseDiffusionModel& PoseDiffusionModel::operator=(PoseDiffusionModel&&) noexcept = default;

PoseDiffusionModel PoseDiffusionModel::load(const std::filesystem::path& checkpoint) {
  OpenedCheckpoint opened = open_checkpoint(checkpoint, "planner");
  PoseDiffusionConfig config;
  try {
    config = PoseDiffusionConfig::from_json(opened.info.config);
  } catch (const InputError& e) {
    throw InputError(checkpoint.string() + ": " + e.what());
  }
  PoseDiffusionModel model(config, 0);
  load_weights(opened, *model.impl_->net, checkpoint);
  return model;
}

void PoseDiffusionModel::save(const std::filesystem::path& checkpoint, CheckpointInfo info) const {
  info.model = "planner";
  info.config = impl_->config.to_json();
  info.parameters = parameter_count();
  if (info.torch_version.empty()) info.torch_version = torch_version();
  if (info.gopla_version.empty()) info.gopla_version = GOPLA_VERSION;
  write_checkpoint(checkpoint, info, *impl_->net);
}

SampledPoses PoseDiffusionModel::sample(const PoseCondition& condition, const SamplingOptions& options,
                                        const PoseGuidance& guidance) const {
  return impl_->sample(condition, options, guidance);
}
const PoseDiffusionConfig& PoseDiffusionModel::config() const {
  return impl_->config;
}
std::int64_t PoseDiffusionModel::parameter_count() const {
  return count_parameters(*impl_->net);
}

}  // namespace gopla::nn
