// core/nn models: shapes, gradients to every parameter, overfitting one batch,
// guided sampling, determinism.
#include <gtest/gtest.h>

#include <cmath>

#include "gopla/nn/instruction_features.hpp"
#include "model_impls.hpp"
#include "neighbours.hpp"
#include "scenes.hpp"

namespace gopla::nn {
namespace {

using testing::box_anchor;
using testing::cube_points;
using testing::label_around;
using testing::small_instruction_config;
using testing::small_mapper_config;
using testing::small_planner_config;
using testing::table_with_box;

void expect_every_parameter_has_a_gradient(torch::nn::Module& module) {
  for (const auto& item : module.named_parameters()) {
    const torch::Tensor& p = item.value();
    ASSERT_TRUE(p.grad().defined()) << item.key();
    EXPECT_GT(p.grad().abs().sum().item().toDouble(), 0.0) << item.key() << " gets no gradient";
  }
}

// Two plans on the table scene with their labels: left of and behind the box.
std::vector<AffordanceExample> mapper_examples(const AffordanceModel::Impl& model) {
  const Eigen::Matrix3Xf points = table_with_box();
  const SceneIndices indices = scene_indices(points, model.config);
  std::vector<AffordanceExample> out;
  for (const auto& [relation, target] : {std::pair{Relation::Left, Eigen::Vector3f(-0.05F, 0.1F, 0)},
                                         std::pair{Relation::Behind, Eigen::Vector3f(0.1F, 0.25F, 0)}}) {
    AffordanceExample e = affordance_example(points, indices, box_anchor(relation),
                                             Eigen::Vector3f::Constant(0.08F), model.categories->of("box"));
    const Eigen::VectorXf label = label_around(points, target);
    e.label = torch::from_blob(const_cast<float*>(label.data()), {label.size()}).clone();
    out.push_back(std::move(e));
  }
  return out;
}

AffordanceBatch as_batch(const std::vector<AffordanceExample>& examples) {
  std::vector<const AffordanceExample*> p;
  for (const auto& e : examples) p.push_back(&e);
  return collate(p);
}

TEST(Mapper, ShapesAndGradientsReachEveryParameter) {
  AffordanceModel::Impl model(small_mapper_config(), 1);
  const AffordanceBatch batch = as_batch(mapper_examples(model));
  const torch::Tensor logits = model.net->forward(batch);
  EXPECT_EQ(logits.sizes(), (std::vector<int64_t>{2, table_with_box().cols()}));
  torch::binary_cross_entropy_with_logits(logits, batch.label).backward();
  expect_every_parameter_has_a_gradient(*model.net);
}

// 300 Adam steps on one batch: the first and last BCE, and its floor (with
// soft labels BCE cannot reach 0: the floor is the labels' own entropy).
struct Overfit {
  double first = 0, last = 0, floor = 0;
};
Overfit overfit(AffordanceModel::Impl& model, const AffordanceBatch& batch) {
  Overfit r;
  const torch::Tensor y = batch.label.clamp(1e-6, 1 - 1e-6);
  r.floor = -(y * y.log() + (1 - y) * (1 - y).log()).mean().item<double>();
  torch::optim::Adam adam(model.net->parameters(), torch::optim::AdamOptions(3e-3));
  for (int step = 0; step < 300; ++step) {
    adam.zero_grad();
    const torch::Tensor loss =
        torch::binary_cross_entropy_with_logits(model.net->forward(batch), batch.label);
    loss.backward();
    adam.step();
    (step == 0 ? r.first : r.last) = loss.item<double>();
  }
  return r;
}

TEST(Mapper, OverfitsOneBatch) {
  AffordanceModel::Impl model(small_mapper_config(), 2);
  const Overfit r = overfit(model, as_batch(mapper_examples(model)));
  EXPECT_LT(r.last - r.floor, 0.1 * (r.first - r.floor))
      << "first " << r.first << " last " << r.last << " floor " << r.floor;
  EXPECT_LT(r.last - r.floor, 0.02);
}

TEST(Mapper, PredictGivesOneMapPerPlanInTheUnitRangeAndRepeats) {
  const AffordanceModel model(small_mapper_config(), 3);
  AffordanceQuery query;
  query.points = table_with_box();
  query.plans = {box_anchor(Relation::Left), box_anchor(Relation::On), box_anchor(Relation::RightFront)};
  const std::vector<Eigen::VectorXf> maps = model.predict(query);
  ASSERT_EQ(maps.size(), 3U);
  for (const auto& m : maps) {
    ASSERT_EQ(m.size(), query.points.cols());
    EXPECT_GE(m.minCoeff(), 0.0F);
    EXPECT_LE(m.maxCoeff(), 1.0F);
  }
  EXPECT_EQ(model.predict(query)[1], maps[1]);
  query.points(0, 0) = std::nanf("");
  EXPECT_THROW((void)model.predict(query), InputError);
}

// V1: two instructions on the table scene, each with its label.
std::vector<AffordanceExample> instruction_examples(const AffordanceModel::Impl& model) {
  const Eigen::Matrix3Xf points = table_with_box();
  const SceneIndices indices = scene_indices(points, model.config);
  std::vector<AffordanceExample> out;
  for (const auto& [text, target] :
       {std::pair{"put the cube left of the box", Eigen::Vector3f(-0.05F, 0.1F, 0)},
        std::pair{"put the cube behind the box", Eigen::Vector3f(0.1F, 0.25F, 0)}}) {
    AffordanceExample e = instruction_example(points, indices, {box_anchor()}, *model.categories,
                                              Eigen::Vector3f::Constant(0.08F),
                                              instruction_tokens(text, model.config, *model.categories));
    const Eigen::VectorXf label = label_around(points, target);
    e.label = torch::from_blob(const_cast<float*>(label.data()), {label.size()}).clone();
    out.push_back(std::move(e));
  }
  return out;
}

TEST(InstructionMapper, ShapesAndGradientsReachEveryParameter) {
  AffordanceModel::Impl model(small_instruction_config(), 1);
  const std::vector<AffordanceExample> examples = instruction_examples(model);
  EXPECT_EQ(examples[0].features.size(1), kScenePointFeatureCount + model.config.category_dim);
  EXPECT_EQ(examples[0].words.size(0), model.config.max_words);
  EXPECT_NE(examples[0].words[6].item<int64_t>(), 0);
  EXPECT_EQ(examples[0].words[7].item<int64_t>(), 0) << "seven words, then padding";
  const AffordanceBatch batch = as_batch(examples);
  const torch::Tensor logits = model.net->forward(batch);
  EXPECT_EQ(logits.sizes(), (std::vector<int64_t>{2, table_with_box().cols()}));
  // A subset of the points decodes the same logits as the whole.
  const torch::Tensor queries = torch::tensor({{0, 5, 300}, {1, 2, 3}}, torch::kInt64);
  EXPECT_TRUE(torch::allclose(model.net->forward(batch, queries), logits.gather(1, queries), 1e-5, 1e-6));
  torch::binary_cross_entropy_with_logits(logits, batch.label).backward();
  expect_every_parameter_has_a_gradient(*model.net);
}

// The two instructions differ in one word: overfitting both at once means the
// network reads the words, not only the scene.
TEST(InstructionMapper, OverfitsTwoInstructionsOnOneScene) {
  AffordanceModel::Impl model(small_instruction_config(), 2);
  const Overfit r = overfit(model, as_batch(instruction_examples(model)));
  EXPECT_LT(r.last - r.floor, 0.1 * (r.first - r.floor))
      << "first " << r.first << " last " << r.last << " floor " << r.floor;
}

TEST(InstructionMapper, PredictGivesOneMapOfTheInstruction) {
  const AffordanceModel model(small_instruction_config(), 3);
  AffordanceQuery query;
  query.points = table_with_box();
  query.objects = {box_anchor()};
  query.plans = {box_anchor(Relation::Left), box_anchor(Relation::On)};  // not read
  EXPECT_TRUE(model.predict(query).empty()) << "no instruction, no map";
  query.instruction = "Put it on the left of the box.";
  const std::vector<Eigen::VectorXf> maps = model.predict(query);
  ASSERT_EQ(maps.size(), 1U);
  ASSERT_EQ(maps[0].size(), query.points.cols());
  EXPECT_GE(maps[0].minCoeff(), 0.0F);
  EXPECT_LE(maps[0].maxCoeff(), 1.0F);
  EXPECT_EQ(model.predict(query)[0], maps[0]);
  query.instruction = "Put it behind the box.";
  EXPECT_NE(model.predict(query)[0], maps[0]);
}

PoseExample planner_example(const PoseDiffusionConfig& config, double x = -0.2, double y = 0.1,
                            double yaw = 0.5) {
  const Eigen::Matrix3Xf scene = table_with_box();
  const Eigen::VectorXf fine = label_around(scene, {-0.2F, 0.1F, 0});
  PoseExample e = pose_example(scene, fine, fine, cube_points(0.08F, 300), config, 0);
  const Eigen::Vector3f frame(e.frame[0].item<float>(), e.frame[1].item<float>(), e.frame[2].item<float>());
  e.target = normalise_pose(x, y, yaw, frame);
  return e;
}

torch::Tensor planner_loss(PoseDiffusionModel::Impl& model, const PoseBatchTensors& b, int64_t step) {
  const int64_t n = b.target.size(0);
  torch::manual_seed(static_cast<uint64_t>(step));
  const torch::Tensor t = torch::randint(1, model.config.steps + 1, {n, 4}, torch::kInt64);
  std::vector<float> ab;
  for (int k = 0; k <= model.config.steps; ++k) ab.push_back(static_cast<float>(model.schedule.alpha_bar(k)));
  const torch::Tensor a = torch::tensor(ab).index_select(0, t.reshape({-1})).view({n, 4, 1});
  const torch::Tensor x0 = b.target.unsqueeze(1).expand({n, 4, 4});
  const torch::Tensor x_t = a.sqrt() * x0 + (1 - a).sqrt() * torch::randn({n, 4, 4});
  const torch::Tensor pred = model.net->denoise(
      x_t, model.net->spatial(x_t, b), t.to(torch::kFloat32) / model.config.steps, model.net->condition(b));
  return torch::mse_loss(pred, x0);
}

TEST(Planner, ShapesAndGradientsReachEveryParameter) {
  PoseDiffusionModel::Impl model(small_planner_config(), 4);
  const PoseExample e = planner_example(model.config);
  const PoseBatchTensors b = collate(std::vector<const PoseExample*>{&e, &e});
  EXPECT_EQ(model.net->condition(b).sizes(), (std::vector<int64_t>{2, model.config.width}));
  EXPECT_EQ(model.net->spatial(torch::zeros({2, 5, 4}), b).sizes(), (std::vector<int64_t>{2, 5, 1}));
  planner_loss(model, b, 0).backward();
  expect_every_parameter_has_a_gradient(*model.net);
}

TEST(Planner, OverfitsOneBatch) {
  PoseDiffusionModel::Impl model(small_planner_config(), 5);
  const PoseExample e = planner_example(model.config);
  const PoseBatchTensors b = collate(std::vector<const PoseExample*>{&e});
  torch::optim::Adam adam(model.net->parameters(), torch::optim::AdamOptions(2e-3));
  double first = 0, last = 0;
  for (int step = 0; step < 300; ++step) {
    adam.zero_grad();
    const torch::Tensor loss = planner_loss(model, b, step);
    loss.backward();
    adam.step();
    (step == 0 ? first : last) = loss.item<double>();
  }
  EXPECT_LT(last, 0.01) << "first " << first;
  EXPECT_LT(last, 0.05 * first);
}

PoseCondition condition_for_tests() {
  PoseCondition c;
  c.scene_points = table_with_box();
  c.fine = label_around(c.scene_points, {-0.2F, 0.1F, 0});
  c.coarse = c.fine;
  c.object_points = cube_points(0.08F, 300);
  return c;
}

// A quadratic pull towards (0.3, -0.2), with its gradient.
void pull(const PoseBatch& poses, Eigen::ArrayXd& cost, Eigen::Array<double, Eigen::Dynamic, 3>& gradient) {
  for (Eigen::Index i = 0; i < poses.size(); ++i) {
    const double dx = poses.poses(i, 0) - 0.3, dy = poses.poses(i, 1) + 0.2;
    cost(i) = 100 * (dx * dx + dy * dy);
    gradient(i, 0) = 200 * dx;
    gradient(i, 1) = 200 * dy;
  }
}

double mean_cost(const PoseBatch& poses) {
  Eigen::ArrayXd cost = Eigen::ArrayXd::Zero(poses.size());
  Eigen::Array<double, Eigen::Dynamic, 3> g = Eigen::Array<double, Eigen::Dynamic, 3>::Zero(poses.size(), 3);
  pull(poses, cost, g);
  return cost.mean();
}

TEST(Planner, GuidedSamplingLowersTheGuidedCost) {
  // Guidance acts through the network's Jacobian, so the model must first
  // learn something: poses spread over the whole table of this scene.
  PoseDiffusionModel model(small_planner_config(), 6);
  std::vector<PoseExample> examples;
  for (int i = 0; i < 64; ++i)
    examples.push_back(
        planner_example(model.config(), -0.35 + 0.7 * (i % 8) / 7.0, -0.35 + 0.7 * (i / 8) / 7.0, i));
  torch::optim::Adam adam(model.impl().net->parameters(), torch::optim::AdamOptions(2e-3));
  for (int step = 0; step < 300; ++step) {
    std::vector<const PoseExample*> batch;
    for (int j = 0; j < 8; ++j) batch.push_back(&examples[static_cast<std::size_t>((step * 8 + j) % 64)]);
    adam.zero_grad();
    planner_loss(model.impl(), collate(batch), step).backward();
    adam.step();
  }
  SamplingOptions options;
  options.hypotheses = 40;
  options.steps = 10;
  const SampledPoses free = model.sample(condition_for_tests(), options);
  const SampledPoses guided = model.sample(condition_for_tests(), options, pull);
  EXPECT_EQ(free.guided_steps, 0);
  EXPECT_EQ(guided.guided_steps, 10);
  ASSERT_EQ(guided.poses.size(), 40);
  EXPECT_LT(mean_cost(guided.poses), 0.7 * mean_cost(free.poses));  // measured: 0.56
}

TEST(Planner, TheSameSeedGivesTheSameSamples) {
  const PoseDiffusionModel model(small_planner_config(), 7);
  SamplingOptions options;
  options.hypotheses = 16;
  options.seed = 11;
  const SampledPoses a = model.sample(condition_for_tests(), options, pull);
  const SampledPoses b = model.sample(condition_for_tests(), options, pull);
  EXPECT_TRUE((a.poses.poses == b.poses.poses).all());
  options.seed = 12;
  const SampledPoses c = model.sample(condition_for_tests(), options, pull);
  EXPECT_FALSE((a.poses.poses == c.poses.poses).all());
  // Two models from the same seed are the same model.
  const PoseDiffusionModel twin(small_planner_config(), 7);
  options.seed = 11;
  EXPECT_TRUE((twin.sample(condition_for_tests(), options, pull).poses.poses == a.poses.poses).all());
}

TEST(Planner, BadConditionsAreInputErrors) {
  const PoseDiffusionModel model(small_planner_config(), 8);
  PoseCondition c = condition_for_tests();
  c.fine.resize(3);
  EXPECT_THROW((void)model.sample(c, {}), InputError);
  c = condition_for_tests();
  c.object_points.resize(3, 0);
  EXPECT_THROW((void)model.sample(c, {}), InputError);
}

}  // namespace
}  // namespace gopla::nn

// Input dropout reads some entries as the mean (0 once standardised) in
// training, a fresh draw every step, and every entry at inference.
TEST(Recogniser, InputDropoutActsInTrainingOnly) {
  gopla::nn::RecogniserConfig config = gopla::nn::RecogniserConfig::standard();
  config.dropout = 0;
  config.input_dropout = 0.5;
  torch::manual_seed(3);
  gopla::nn::RecogniserNet net(config);
  const torch::Tensor x = torch::ones({8, config.inputs});
  net->train();
  const torch::Tensor a = net->forward(x), b = net->forward(x);
  EXPECT_FALSE(torch::allclose(a, b));
  net->eval();
  const torch::Tensor c = net->forward(x), d = net->forward(x);
  EXPECT_TRUE(torch::equal(c, d));
  config.input_dropout = 0;
  gopla::nn::RecogniserNet plain(config);
  torch::NoGradGuard no_grad;
  for (std::size_t k = 0; k < plain->parameters().size(); ++k)
    plain->parameters()[k].copy_(net->parameters()[k]);
  plain->eval();
  EXPECT_TRUE(torch::allclose(plain->forward(x), c)) << "inference reads every entry, unscaled";

  EXPECT_EQ(gopla::nn::RecogniserConfig::from_json({{"input_dropout", 0.2}}).input_dropout, 0.2);
  EXPECT_EQ(gopla::nn::RecogniserConfig::from_json(config.to_json()).input_dropout, 0.0);
  EXPECT_THROW((void)gopla::nn::RecogniserConfig::from_json({{"input_dropout", 1.0}}), gopla::InputError);
  EXPECT_THROW((void)gopla::nn::RecogniserConfig::from_json({{"input_dropout", "some"}}), gopla::InputError);
}
