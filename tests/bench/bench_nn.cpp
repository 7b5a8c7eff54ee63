// The learned stages on the CPU (docs/performance.md, "Learned stages"):
// mapper inference (2048 points, 3 plans), planner inference (80 hypotheses,
// the inference step count, guidance on), and one training step of each
// model at the paper's batch sizes (samples per second as a counter).
#include <benchmark/benchmark.h>

#include <cmath>

#include "model_impls.hpp"

namespace gopla::nn {
namespace {

// As the plugins run them (their `threads` param): one libtorch thread.
[[maybe_unused]] const bool kOneThread = [] {
  at::set_num_threads(1);
  return true;
}();

// A 1 m table of 2048 points: a grid with three boxes standing on it.
Eigen::Matrix3Xf scene_points() {
  Eigen::Matrix3Xf p(3, 2048);
  for (int i = 0; i < 2048; ++i) {
    const auto f = static_cast<float>(i);
    if (i < 1600) {
      p.col(i) << -0.5F + static_cast<float>(i % 40) / 39.0F, -0.5F + static_cast<float>(i / 40) / 39.0F,
          0.0F;
    } else {
      const int box = i % 3;
      p.col(i) << -0.3F + 0.3F * static_cast<float>(box) + 0.05F * std::sin(f), 0.1F * std::cos(f * 1.3F),
          0.1F * (0.5F + 0.5F * std::sin(f * 0.7F));
    }
  }
  return p;
}

Eigen::VectorXf bump(const Eigen::Matrix3Xf& points, Eigen::Vector3f at) {
  Eigen::VectorXf v(points.cols());
  for (Eigen::Index i = 0; i < points.cols(); ++i)
    v(i) =
        static_cast<float>(1 - std::min(std::pow((points.col(i) - at).norm() * 1000, 0.95), 200.0) / 200.0);
  return v;
}

Eigen::Matrix3Xf object_points() {
  Eigen::Matrix3Xf p(3, 512);
  for (int i = 0; i < 512; ++i) {
    const auto f = static_cast<float>(i);
    p.col(i) << 0.04F * std::sin(f * 12.9898F), 0.04F * std::sin(f * 78.233F),
        0.05F + 0.05F * std::sin(f * 37.7F);
  }
  return p;
}

AffordanceQuery mapper_query() {
  AffordanceQuery q;
  q.points = scene_points();
  for (const Relation r : {Relation::Left, Relation::Behind, Relation::On}) {
    AnchorQuery a;
    a.center = {0.0F, 0.0F, 0.05F};
    a.size = {0.1F, 0.2F, 0.1F};
    a.category = "book";
    a.relation = r;
    q.plans.push_back(a);
  }
  return q;
}

void BM_MapperInference(benchmark::State& state) {
  const AffordanceModel model(AffordanceModelConfig::standard(), 0);
  const AffordanceQuery q = mapper_query();
  for (auto _ : state) benchmark::DoNotOptimize(model.predict(q));
  state.counters["parameters"] = static_cast<double>(model.parameter_count());
}
BENCHMARK(BM_MapperInference)->Unit(benchmark::kMillisecond)->UseRealTime();

PoseCondition planner_condition() {
  PoseCondition c;
  c.scene_points = scene_points();
  c.fine = bump(c.scene_points, {-0.2F, 0.2F, 0});
  c.coarse = c.fine;
  c.object_points = object_points();
  return c;
}

// A cost with a gradient, about as cheap as the real terms are not: the
// figure is the network's share.
void quadratic(const PoseBatch& poses, Eigen::ArrayXd& cost,
               Eigen::Array<double, Eigen::Dynamic, 3>& gradient) {
  for (Eigen::Index i = 0; i < poses.size(); ++i) {
    cost(i) = poses.poses(i, 0) * poses.poses(i, 0) + poses.poses(i, 1) * poses.poses(i, 1);
    gradient(i, 0) = 2 * poses.poses(i, 0);
    gradient(i, 1) = 2 * poses.poses(i, 1);
  }
}

void BM_PlannerInference(benchmark::State& state) {
  const PoseDiffusionModel model(PoseDiffusionConfig{}, 0);
  const PoseCondition c = planner_condition();
  SamplingOptions options;
  options.hypotheses = 80;
  options.steps = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(model.sample(c, options, quadratic));
  state.counters["parameters"] = static_cast<double>(model.parameter_count());
}
BENCHMARK(BM_PlannerInference)->Arg(10)->Arg(20)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_MapperTrainingStep(benchmark::State& state) {
  AffordanceModel::Impl model(AffordanceModelConfig::standard(), 0);
  const AffordanceQuery q = mapper_query();
  const SceneIndices indices = scene_indices(q.points, model.config);
  std::vector<AffordanceExample> examples;
  for (int i = 0; i < 4; ++i) {
    examples.push_back(affordance_example(q.points, indices, q.plans[static_cast<std::size_t>(i % 3)],
                                          {0.1F, 0.1F, 0.1F}, model.categories->of("book")));
    const Eigen::VectorXf label = bump(q.points, {-0.2F, 0.0F, 0.0F});
    examples.back().label = torch::from_blob(const_cast<float*>(label.data()), {label.size()}).clone();
  }
  std::vector<const AffordanceExample*> pointers;
  for (const auto& e : examples) pointers.push_back(&e);
  const AffordanceBatch batch = collate(pointers);
  const torch::Tensor queries = torch::randint(0, 2048, {4, model.config.query_points}, torch::kInt64);
  const torch::Tensor label = batch.label.gather(1, queries);
  torch::optim::Adam adam(model.net->parameters(), torch::optim::AdamOptions(1e-4));
  for (auto _ : state) {
    adam.zero_grad();
    torch::binary_cross_entropy_with_logits(model.net->forward(batch, queries), label).backward();
    adam.step();
  }
  state.counters["samples/s"] =
      benchmark::Counter(4.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MapperTrainingStep)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_PlannerTrainingStep(benchmark::State& state) {
  PoseDiffusionModel::Impl model(PoseDiffusionConfig{}, 0);
  const PoseCondition c = planner_condition();
  PoseExample e = pose_example(c.scene_points, c.fine, c.coarse, c.object_points, model.config, 0);
  e.target = torch::tensor({0.1F, 0.2F, 1.0F, 0.0F});
  const std::vector<const PoseExample*> pointers(32, &e);
  const PoseBatchTensors b = collate(pointers);
  torch::optim::Adam adam(model.net->parameters(), torch::optim::AdamOptions(1e-4));
  for (auto _ : state) {
    const torch::Tensor x0 = b.target.unsqueeze(1).expand({32, 4, 4});
    const torch::Tensor x_t = 0.7 * x0 + 0.7 * torch::randn({32, 4, 4});
    const torch::Tensor t = torch::rand({32, 4});
    adam.zero_grad();
    torch::mse_loss(model.net->denoise(x_t, model.net->spatial(x_t, b), t, model.net->condition(b)), x0)
        .backward();
    adam.step();
  }
  state.counters["samples/s"] =
      benchmark::Counter(32.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PlannerTrainingStep)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace gopla::nn

BENCHMARK_MAIN();
