// The recogniser's trainer: cross-entropy over the categories of the objects
// a scene shows.
#include <algorithm>
#include <iomanip>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "gopla/nn/recogniser.hpp"
#include "instance_views.hpp"
#include "model_impls.hpp"
#include "modules.hpp"
#include "trainer.hpp"

namespace gopla::nn {

namespace {

// The recogniser: cross-entropy over the categories, one example per object
// a scene shows; validation also counts top-1 and top-3 hits.
class RecogniserTrainer final : public Trainer {
 public:
  RecogniserTrainer(const RecogniserConfig& config, std::uint64_t seed) : model_(config, seed) {
    for (std::size_t k = 0; k < config.categories.size(); ++k)
      index_of_[config.categories[k]] = static_cast<int64_t>(k);
  }

  [[nodiscard]] int min_points() const { return model_.config.min_points; }

  void add(const std::vector<InstanceView>& views, bool validation) {
    for (const InstanceView& v : views) {
      const auto k = index_of_.find(v.category);
      if (k == index_of_.end()) {
        ++skipped_;
        continue;
      }
      // A shape-only model (inputs: the shape descriptor's length) learns the
      // shape entries of the full descriptor.
      const auto d = static_cast<std::size_t>(model_.config.inputs);
      if (v.descriptor.size() < d)
        throw InputError("recogniser training: a descriptor of " + std::to_string(v.descriptor.size()) +
                         " entries, the model reads " + std::to_string(d));
      auto& set = validation ? val_ : train_;
      set.descriptors.insert(set.descriptors.end(), v.descriptor.begin(),
                             v.descriptor.begin() + static_cast<std::ptrdiff_t>(d));
      set.labels.push_back(k->second);
    }
  }

  // After the last add: the training split's standardisation (kept from the
  // checkpoint when resuming), then the examples as tensors.
  void finish() {
    RecogniserConfig& c = model_.config;
    const int64_t d = c.inputs;
    if (c.feature_mean.empty() && !train_.labels.empty()) {
      const torch::Tensor x = float_tensor(train_.descriptors.data(), {train_.size(), d});
      const torch::Tensor mean = x.mean(0), sd = x.std(0, /*unbiased=*/false);
      c.feature_mean.assign(mean.data_ptr<float>(), mean.data_ptr<float>() + d);
      c.feature_std.assign(sd.data_ptr<float>(), sd.data_ptr<float>() + d);
    }
    model_.net->set_standardisation(c.feature_mean, c.feature_std);
    if (c.balanced && !train_.labels.empty()) {
      // weight_k = N / (K n_k) over the classes present; absent ones weigh 0.
      std::vector<float> count(c.categories.size(), 0.0F);
      for (const int64_t label : train_.labels) count[static_cast<std::size_t>(label)] += 1;
      const auto present =
          static_cast<float>(std::count_if(count.begin(), count.end(), [](float n) { return n > 0; }));
      std::vector<float> weight(count.size(), 0.0F);
      for (std::size_t k = 0; k < count.size(); ++k)
        if (count[k] > 0) weight[k] = static_cast<float>(train_.labels.size()) / (present * count[k]);
      class_weight_ = float_tensor(weight.data(), {static_cast<int64_t>(weight.size())}).clone();
    }
    for (Examples* set : {&train_, &val_}) {
      set->x = float_tensor(set->descriptors.data(), {set->size(), d});
      set->y = long_tensor(set->labels, {set->size()});
    }
  }

  std::size_t size(bool validation) const override {
    return static_cast<std::size_t>((validation ? val_ : train_).size());
  }
  torch::Tensor loss(const std::vector<std::size_t>& batch, bool validation,
                     std::uint64_t /*seed*/) override {
    const Examples& set = validation ? val_ : train_;
    std::vector<int64_t> rows(batch.begin(), batch.end());
    const torch::Tensor index = long_tensor(rows, {static_cast<int64_t>(rows.size())});
    const torch::Tensor logits = model_.net->forward(set.x.index_select(0, index));
    const torch::Tensor labels = set.y.index_select(0, index);
    if (validation) {
      const torch::Tensor top = std::get<1>(logits.topk(std::min<int64_t>(3, logits.size(1)), 1));
      const torch::Tensor hit = top.eq(labels.unsqueeze(1));
      top1_ += hit.select(1, 0).sum().item<int64_t>();
      top3_ += hit.any(1).sum().item<int64_t>();
      counted_ += labels.size(0);
    }
    if (class_weight_.defined())
      return torch::nn::functional::cross_entropy(
          logits, labels, torch::nn::functional::CrossEntropyFuncOptions().weight(class_weight_));
    return torch::nn::functional::cross_entropy(logits, labels);
  }
  torch::nn::Module& module() override { return *model_.net; }
  nlohmann::json config() const override { return model_.config.to_json(); }
  std::string name() const override { return "recogniser"; }
  std::string validation_note() override {
    if (counted_ == 0) return {};
    const double n = static_cast<double>(counted_);
    std::ostringstream s;
    s << std::fixed << std::setprecision(1) << "validation top-1 " << 100.0 * static_cast<double>(top1_) / n
      << " %, top-3 " << 100.0 * static_cast<double>(top3_) / n << " % of " << counted_ << " objects";
    top1_ = top3_ = counted_ = 0;
    return s.str();
  }
  [[nodiscard]] std::string skipped_note() const {
    return std::to_string(skipped_) + " objects skipped: their category is not one of the model's";
  }
  [[nodiscard]] int skipped() const { return skipped_; }

 private:
  struct Examples {
    std::vector<float> descriptors;
    std::vector<int64_t> labels;
    torch::Tensor x, y;
    [[nodiscard]] int64_t size() const { return static_cast<int64_t>(labels.size()); }
  };
  CategoryRecogniser::Impl model_;
  std::map<std::string, int64_t> index_of_;
  Examples train_, val_;
  torch::Tensor class_weight_;  // undefined: every example weighs the same
  int skipped_ = 0;
  int64_t top1_ = 0, top3_ = 0, counted_ = 0;
};

}  // namespace

std::unique_ptr<Trainer> make_recogniser_trainer(const TrainerInputs& inputs) {
  const TrainOptions& options = inputs.options;
  RecogniserConfig config = RecogniserConfig::from_json(inputs.config);
  // A detector's segments include ones that are no whole object: a class of their own.
  if (options.object_views && std::find(config.categories.begin(), config.categories.end(),
                                        kNoObjectCategory) == config.categories.end())
    config.categories.emplace_back(kNoObjectCategory);
  auto recogniser = std::make_unique<RecogniserTrainer>(config, options.seed);
  HiddenBottom how;
  how.views = config.hidden_bottom_views;
  how.seed = options.seed;
  how.min_points = config.min_points;
  const std::vector<std::vector<InstanceView>> views = read_instance_views(
      inputs.data, recogniser->min_points(), inputs.readers, options.object_views, how, config.mask_views);
  for (std::size_t i = 0; i < inputs.data.samples.size(); ++i) recogniser->add(views[i], inputs.is_val[i]);
  recogniser->finish();
  if (recogniser->skipped() > 0) inputs.note(recogniser->skipped_note());
  return recogniser;
}

}  // namespace gopla::nn
