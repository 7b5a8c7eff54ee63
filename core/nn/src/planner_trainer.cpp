// The planner's trainer: the denoising loss of the pose diffusion model (paper
// eq. 4), one example per scene, conditioned on its fine and coarse maps.
#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "diffusion.hpp"
#include "model_impls.hpp"
#include "trainer.hpp"
#include "training_data.hpp"

namespace gopla::nn {

namespace {

// The default coarse map of a training scene: the label shape (R = 0.1 m)
// of the distance to the nearest of the top-20 % points of the fine map.
Eigen::VectorXd simple_coarse(const Eigen::Matrix3Xd& points, const Eigen::VectorXd& fine) {
  const double high = 0.8 * fine.maxCoeff();
  Eigen::VectorXd coarse = Eigen::VectorXd::Zero(points.cols());
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    double nearest = 1e9;
    for (Eigen::Index j = 0; j < points.cols(); ++j)
      if (fine(j) >= high) nearest = std::min(nearest, (points.col(i) - points.col(j)).norm());
    coarse(i) = 1 - std::min(std::pow(nearest * 1000, 0.95), 100.0) / 100.0;
  }
  return coarse;
}

class PlannerTrainer final : public Trainer {
 public:
  PlannerTrainer(const PoseDiffusionConfig& config, std::uint64_t seed) : model_(config, seed) {
    std::vector<float> ab;
    for (int t = 0; t <= config.steps; ++t) ab.push_back(static_cast<float>(model_.schedule.alpha_bar(t)));
    alpha_bar_ = torch::tensor(ab);
  }

  void add(const TrainingSample& s, const TrainOptions::CoarseMap& coarse_map, bool validation) {
    const Eigen::Matrix3Xd points = s.points.cast<double>();
    const Eigen::VectorXd fine = s.label.cast<double>();
    const Eigen::VectorXf coarse =
        (coarse_map ? coarse_map(points, fine) : simple_coarse(points, fine)).cast<float>();
    PoseExample e = pose_example(s.points, s.label, coarse, s.object, model_.config, s.index);
    const Eigen::Vector3f frame(e.frame[0].item<float>(), e.frame[1].item<float>(), e.frame[2].item<float>());
    e.target = normalise_pose(s.pose.x, s.pose.y, s.pose.yaw, frame);
    (validation ? val_ : train_).push_back(std::move(e));
  }

  std::size_t size(bool validation) const override { return (validation ? val_ : train_).size(); }

  // Paper eq. 4: ‖T̂ − T̄⁰‖² at a uniform step k, T^k drawn from q(T^k | T̂).
  // Four noisy copies of each scene share one conditioning pass.
  torch::Tensor loss(const std::vector<std::size_t>& batch, bool validation, std::uint64_t seed) override {
    std::vector<const PoseExample*> examples;
    for (std::size_t i : batch) examples.push_back(&(validation ? val_ : train_)[i]);
    const PoseBatchTensors b = collate(examples);
    const int64_t n = b.target.size(0), copies = 4;
    GaussianSource random(seed);
    torch::Tensor t = torch::empty({n, copies}, torch::kInt64), noise = torch::empty({n, copies, 4});
    for (int64_t i = 0; i < n * copies; ++i)
      t.data_ptr<int64_t>()[i] =
          1 + static_cast<int64_t>(random.uniform() * model_.config.steps) % model_.config.steps;
    for (int64_t i = 0; i < n * copies * 4; ++i)
      noise.data_ptr<float>()[i] = static_cast<float>(random.next());
    const torch::Tensor ab = alpha_bar_.index_select(0, t.reshape({-1})).view({n, copies, 1});
    const torch::Tensor x0 = b.target.unsqueeze(1).expand({n, copies, 4});
    const torch::Tensor x_t = ab.sqrt() * x0 + (1 - ab).sqrt() * noise;
    const torch::Tensor z_c = model_.net->condition(b);
    const torch::Tensor predicted =
        model_.net->denoise(x_t, model_.net->spatial(x_t, b),
                            t.to(torch::kFloat32) / static_cast<float>(model_.config.steps), z_c);
    return torch::mse_loss(predicted, x0);
  }
  torch::nn::Module& module() override { return *model_.net; }
  nlohmann::json config() const override { return model_.config.to_json(); }
  std::string name() const override { return "planner"; }

 private:
  PoseDiffusionModel::Impl model_;
  torch::Tensor alpha_bar_;
  std::vector<PoseExample> train_, val_;
};

}  // namespace

std::unique_ptr<Trainer> make_planner_trainer(const TrainerInputs& inputs) {
  auto planner =
      std::make_unique<PlannerTrainer>(PoseDiffusionConfig::from_json(inputs.config), inputs.options.seed);
  for (std::size_t i = 0; i < inputs.data.samples.size(); ++i)
    planner->add(inputs.data.samples[i], inputs.options.coarse_map, inputs.is_val[i]);
  return planner;
}

}  // namespace gopla::nn
