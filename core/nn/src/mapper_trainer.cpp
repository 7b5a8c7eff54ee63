// The mapper's trainer: binary cross-entropy of the affordance map, one
// example per plan whose anchor a scene shows (condition "instruction": one
// per scene, over its instructions).
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "diffusion.hpp"
#include "gopla/nn/features.hpp"
#include "model_impls.hpp"
#include "modules.hpp"
#include "neighbours.hpp"
#include "permutation.hpp"
#include "trainer.hpp"
#include "training_data.hpp"

namespace gopla::nn {

namespace {

// The scene at the model's point count (farthest points, seeded by the sample);
// `picked` gets their indices, none when the count is already the model's.
Eigen::Matrix3Xf resampled(const Eigen::Matrix3Xf& points, int count, std::uint64_t seed,
                           std::vector<std::int64_t>* picked) {
  *picked = points.cols() == count ? std::vector<std::int64_t>() : sample_farthest(points, count, seed);
  return picked->empty() ? points : gather(points, *picked);
}

// The indices of each instance's points in the sample's scene (id -> points).
std::map<int, std::vector<std::int64_t>> points_by_instance(const TrainingSample& s) {
  std::map<int, std::vector<std::int64_t>> members;
  for (std::size_t i = 0; i < s.instance.size(); ++i)
    members[s.instance[i]].push_back(static_cast<std::int64_t>(i));
  return members;
}

class MapperTrainer final : public Trainer {
 public:
  MapperTrainer(const AffordanceModelConfig& config, std::uint64_t seed) : model_(config, seed) {}

  void add(const TrainingSample& s, bool validation) {
    const auto& c = model_.config;
    std::vector<std::int64_t> picked;
    const Eigen::Matrix3Xf points = resampled(s.points, c.points, s.index, &picked);
    const SceneIndices indices = scene_indices(points, c, s.index);
    const torch::Tensor label =
        torch::from_blob(const_cast<float*>(s.label.data()), {s.label.size()}).clone();
    const torch::Tensor picked_label =
        picked.empty() ? label : label.index_select(0, torch::tensor(picked, torch::kInt64));
    const Eigen::Vector3f object_size = s.object.rowwise().maxCoeff() - s.object.rowwise().minCoeff();
    if (c.by_instruction()) {
      add_instruction(s, points, indices, object_size, picked_label, validation);
      return;
    }
    const std::map<int, std::vector<std::int64_t>> members = points_by_instance(s);
    for (const Plan& plan : s.plans) {
      const auto anchor_points = members.find(plan.anchor_id);
      if (anchor_points == members.end()) {
        ++skipped_;
        continue;  // the anchor is hidden in this rendering
      }
      AnchorQuery anchor = anchor_from_points(gather(s.points, anchor_points->second));
      anchor.category = plan.anchor_class;
      anchor.relation = plan.relation;
      AffordanceExample e =
          affordance_example(points, indices, anchor, object_size, model_.categories->of(plan.anchor_class));
      e.label = picked_label;
      (validation ? val_ : train_).push_back(std::move(e));
    }
  }

  std::size_t size(bool validation) const override { return (validation ? val_ : train_).size(); }
  // Condition "instruction": each example reads one of its sample's
  // instructions, drawn per step (in validation, a fixed one). With
  // query_points below the points, a random subset of them is decoded.
  torch::Tensor loss(const std::vector<std::size_t>& batch, bool validation, std::uint64_t seed) override {
    GaussianSource random(seed);
    std::vector<AffordanceExample> chosen;
    chosen.reserve(batch.size());
    for (std::size_t i : batch) {
      chosen.push_back((validation ? val_ : train_)[i]);  // tensors are shared, not copied
      if (model_.config.by_instruction()) {
        const auto& options = (validation ? val_words_ : train_words_)[i];
        const std::size_t k =
            validation ? i % options.size()
                       : static_cast<std::size_t>(random.uniform() * static_cast<double>(options.size())) %
                             options.size();
        chosen.back().words = options[k].words;
        chosen.back().word_features = options[k].features;
      }
    }
    std::vector<const AffordanceExample*> examples;
    for (const auto& e : chosen) examples.push_back(&e);
    const AffordanceBatch b = collate(examples);
    const int64_t n = b.xyz.size(1), q = model_.config.query_points;
    if (q >= n) return torch::binary_cross_entropy_with_logits(model_.net->forward(b), b.label);
    std::vector<std::int64_t> picked;
    for (std::size_t e = 0; e < batch.size(); ++e) {
      const std::vector<std::size_t> order =
          permutation(static_cast<std::size_t>(n), static_cast<std::uint64_t>(random.uniform() * 9.0e18));
      for (int64_t j = 0; j < q; ++j)
        picked.push_back(static_cast<std::int64_t>(order[static_cast<std::size_t>(j)]));
    }
    const torch::Tensor queries = long_tensor(picked, {static_cast<int64_t>(batch.size()), q});
    return torch::binary_cross_entropy_with_logits(model_.net->forward(b, queries),
                                                   b.label.gather(1, queries));
  }
  torch::nn::Module& module() override { return *model_.net; }
  nlohmann::json config() const override { return model_.config.to_json(); }
  std::string name() const override { return "mapper"; }
  int skipped() const { return skipped_; }
  [[nodiscard]] std::string skipped_note() const {
    return std::to_string(skipped_) + (model_.config.by_instruction()
                                           ? " samples skipped: they have no instruction"
                                           : " plans skipped: their anchor is not visible");
  }

 private:
  // V1: the sample's scene with its objects' categories, once; its
  // instructions as the alternatives `loss` draws from.
  void add_instruction(const TrainingSample& s, const Eigen::Matrix3Xf& points, const SceneIndices& indices,
                       const Eigen::Vector3f& object_size, const torch::Tensor& label, bool validation) {
    if (s.instructions.empty()) {
      ++skipped_;
      return;
    }
    std::vector<AnchorQuery> objects;
    for (const auto& [id, indices_of] : points_by_instance(s)) {
      if (s.classes.count(id) == 0) continue;  // the support, the background
      AnchorQuery o = anchor_from_points(gather(s.points, indices_of));
      o.category = s.classes.at(id);
      objects.push_back(o);
    }
    std::vector<InstructionTokens> tokens;
    for (const std::string& text : s.instructions)
      tokens.push_back(instruction_tokens(text, model_.config, *model_.categories));
    AffordanceExample e =
        instruction_example(points, indices, objects, *model_.categories, object_size, tokens.front());
    e.label = label;
    (validation ? val_ : train_).push_back(std::move(e));
    (validation ? val_words_ : train_words_).push_back(std::move(tokens));
  }

  AffordanceModel::Impl model_;
  std::vector<AffordanceExample> train_, val_;
  std::vector<std::vector<InstructionTokens>> train_words_, val_words_;  // condition "instruction"
  int skipped_ = 0;
};

}  // namespace

std::unique_ptr<Trainer> make_mapper_trainer(const TrainerInputs& inputs) {
  auto mapper =
      std::make_unique<MapperTrainer>(AffordanceModelConfig::from_json(inputs.config), inputs.options.seed);
  for (std::size_t i = 0; i < inputs.data.samples.size(); ++i)
    mapper->add(inputs.data.samples[i], inputs.is_val[i]);
  if (mapper->skipped() > 0) inputs.note(mapper->skipped_note());
  return mapper;
}

}  // namespace gopla::nn
