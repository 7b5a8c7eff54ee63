// The training loop of `gopla train` (training.hpp).
#include "gopla/nn/training.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <numeric>
#include <sstream>
#include <thread>

#include "checkpoint_io.hpp"
#include "distributed.hpp"
#include "gopla/kernel/error.hpp"
#include "instance_views.hpp"
#include "model_impls.hpp"
#include "neighbours.hpp"
#include "training_data.hpp"

namespace gopla::nn {

std::filesystem::path resume_path(const std::filesystem::path& out) {
  return out.string() + ".resume";
}
std::filesystem::path log_path(const std::filesystem::path& out) {
  std::filesystem::path p = out;
  return p.replace_extension(".csv");
}
int default_batch(ModelKind model) {
  switch (model) {
    case ModelKind::Mapper:
      return 4;
    case ModelKind::Planner:
      return 32;
    case ModelKind::Recogniser:
      return 128;
  }
  return 32;
}
const char* model_name(ModelKind model) {
  switch (model) {
    case ModelKind::Mapper:
      return "mapper";
    case ModelKind::Planner:
      return "planner";
    case ModelKind::Recogniser:
      return "recogniser";
  }
  return "?";
}

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// A permutation of 0..n-1 from `seed` (Fisher–Yates on SplitMix64).
std::vector<std::size_t> permutation(std::size_t n, std::uint64_t seed) {
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  GaussianSource random(seed);
  for (std::size_t i = n; i > 1; --i) {
    const auto j = static_cast<std::size_t>(random.uniform() * static_cast<double>(i)) % i;
    std::swap(order[i - 1], order[j]);
  }
  return order;
}

Eigen::Matrix3Xf resampled(const Eigen::Matrix3Xf& points, int count, std::uint64_t seed,
                           std::vector<std::int64_t>* picked) {
  *picked = points.cols() == count ? std::vector<std::int64_t>() : sample_farthest(points, count, seed);
  return picked->empty() ? points : gather(points, *picked);
}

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

// The indices of each instance's points in the sample's scene (id -> points).
std::map<int, std::vector<std::int64_t>> points_by_instance(const TrainingSample& s) {
  std::map<int, std::vector<std::int64_t>> members;
  for (std::size_t i = 0; i < s.instance.size(); ++i)
    members[s.instance[i]].push_back(static_cast<std::int64_t>(i));
  return members;
}

// What one model needs from the loop: its examples, the loss of a batch.
class Trainer {
 public:
  virtual ~Trainer() = default;
  virtual std::size_t size(bool validation) const = 0;
  virtual torch::Tensor loss(const std::vector<std::size_t>& batch, bool validation, std::uint64_t seed) = 0;
  virtual torch::nn::Module& module() = 0;
  virtual nlohmann::json config() const = 0;
  virtual std::string name() const = 0;
  // A line on the epoch's validation, once it is done ("" for none).
  virtual std::string validation_note() { return {}; }
};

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
      auto& set = validation ? val_ : train_;
      set.descriptors.insert(set.descriptors.end(), v.descriptor.begin(), v.descriptor.end());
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
  int skipped_ = 0;
  int64_t top1_ = 0, top3_ = 0, counted_ = 0;
};

struct LogRow {
  int epoch;
  double train, val, lr, seconds, rate;
};

void write_log(const std::filesystem::path& file, const std::vector<LogRow>& rows) {
  std::ofstream out(file);
  out << "epoch,train_loss,val_loss,lr,seconds,samples_per_second\n";
  for (const LogRow& r : rows)
    out << r.epoch << ',' << r.train << ',' << r.val << ',' << r.lr << ',' << r.seconds << ',' << r.rate
        << '\n';
  if (!out) throw Error(file.string() + ": cannot write the training log");
}

std::vector<LogRow> rows_from_state(const nlohmann::json& state) {
  std::vector<LogRow> rows;
  for (const auto& r : state.value("log", nlohmann::json::array()))
    rows.push_back({r.at(0).get<int>(), r.at(1).get<double>(), r.at(2).get<double>(), r.at(3).get<double>(),
                    r.at(4).get<double>(), r.at(5).get<double>()});
  return rows;
}

// Where a run stands: the log so far, the best validation loss, and within
// the unfinished epoch the steps done and their loss sum (a stop mid-epoch
// resumes at the next step, so resuming gives the run that never stopped).
nlohmann::json state_of(const std::vector<LogRow>& rows, double best, std::size_t step, double sum,
                        std::size_t seen) {
  nlohmann::json log = nlohmann::json::array();
  for (const LogRow& r : rows) log.push_back({r.epoch, r.train, r.val, r.lr, r.seconds, r.rate});
  return {{"log", log}, {"best_val_loss", best}, {"step", step}, {"loss_sum", sum}, {"seen", seen}};
}

}  // namespace

TrainResult train(const TrainOptions& options, const TrainCallbacks& callbacks) {
  const auto start = Clock::now();
  auto note = [&](const std::string& text) {
    if (callbacks.on_note) callbacks.on_note(text);
  };
  if (options.epochs < 1) throw InputError("--epochs must be at least 1");
  if (options.lr <= 0 || !std::isfinite(options.lr)) throw InputError("--lr must be a positive number");
  if (options.val_split < 0 || options.val_split >= 1) throw InputError("--val-split must be in [0, 1)");
  if (options.out.empty()) throw InputError("--out is required");
  const int batch_size = options.batch > 0 ? options.batch : default_batch(options.model);

  Distributed group = Distributed::from_environment();
  const bool writer = group.rank() == 0;
  const int cores = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  // One intra-op thread unless asked: these small layers ran 2.5x slower on two
  // threads than on one (measured on the 2-core machine, docs/training.md);
  // use the cores with more processes (WORLD_SIZE) instead.
  torch::set_num_threads(options.threads > 0 ? options.threads : 1);

  std::optional<OpenedCheckpoint> resumed;
  nlohmann::json config_json = options.config;
  if (options.resume) {
    resumed.emplace(open_checkpoint(resume_path(options.out), model_name(options.model)));
    config_json = resumed->info.config;  // the model is the one that was being trained
  }

  const TrainingData data = read_training_data(options.data, options.limit, std::min(cores, 4));
  // The split, the batches and the schedule follow from these: resuming with
  // others would silently move samples between training and validation.
  const nlohmann::json run = {{"seed", options.seed},
                              {"val_split", options.val_split},
                              {"limit", options.limit ? *options.limit : 0},
                              {"lr", options.lr},
                              {"batch", batch_size},
                              {"gamma", options.gamma},
                              {"step_epochs", options.step_epochs}};
  if (resumed && resumed->state.contains("run") && resumed->state.at("run") != run)
    throw InputError(resume_path(options.out).string() + ": made with other training options " +
                     resumed->state.at("run").dump() + " than these " + run.dump() +
                     ": resume with the same --seed, --val-split, --limit, --lr and --batch");
  if (resumed && resumed->info.data_hash != data.hash)
    throw InputError(resume_path(options.out).string() + ": made on another data set (hash " +
                     resumed->info.data_hash + ", " + options.data.string() + " has " + data.hash + ")");
  const std::size_t n = data.samples.size();
  const std::vector<std::size_t> order = permutation(n, options.seed);
  std::size_t held_out = static_cast<std::size_t>(std::lround(options.val_split * static_cast<double>(n)));
  if (options.val_split > 0 && n >= 2) held_out = std::clamp<std::size_t>(held_out, 1, n - 1);
  if (n < 2) held_out = 0;
  std::vector<bool> is_val(n, false);
  for (std::size_t i = 0; i < held_out; ++i) is_val[order[i]] = true;

  std::unique_ptr<Trainer> trainer;
  if (options.model == ModelKind::Mapper) {
    auto mapper =
        std::make_unique<MapperTrainer>(AffordanceModelConfig::from_json(config_json), options.seed);
    for (std::size_t i = 0; i < n; ++i) mapper->add(data.samples[i], is_val[i]);
    if (mapper->skipped() > 0) note(mapper->skipped_note());
    trainer = std::move(mapper);
  } else if (options.model == ModelKind::Recogniser) {
    RecogniserConfig config = RecogniserConfig::from_json(config_json);
    // A detector's segments include ones that are no whole object: a class of their own.
    if (options.object_views && std::find(config.categories.begin(), config.categories.end(),
                                          kNoObjectCategory) == config.categories.end())
      config.categories.emplace_back(kNoObjectCategory);
    auto recogniser = std::make_unique<RecogniserTrainer>(config, options.seed);
    const std::vector<std::vector<InstanceView>> views =
        read_instance_views(data, recogniser->min_points(), std::min(cores, 4), options.object_views);
    for (std::size_t i = 0; i < n; ++i) recogniser->add(views[i], is_val[i]);
    recogniser->finish();
    if (recogniser->skipped() > 0) note(recogniser->skipped_note());
    trainer = std::move(recogniser);
  } else {
    auto planner =
        std::make_unique<PlannerTrainer>(PoseDiffusionConfig::from_json(config_json), options.seed);
    for (std::size_t i = 0; i < n; ++i) planner->add(data.samples[i], options.coarse_map, is_val[i]);
    trainer = std::move(planner);
  }
  if (trainer->size(false) == 0) throw InputError(options.data.string() + ": no training example left");
  note("loaded " + std::to_string(n) + " samples: " + std::to_string(trainer->size(false)) +
       " training and " + std::to_string(trainer->size(true)) + " validation examples");

  torch::nn::Module& module = trainer->module();
  const std::vector<torch::Tensor> parameters = module.parameters();
  torch::optim::Adam optimizer(parameters, torch::optim::AdamOptions(options.lr));
  int first_epoch = 0;
  std::size_t first_step = 0, first_seen = 0;
  double best = std::numeric_limits<double>::infinity(), spent = 0, first_sum = 0;
  std::vector<LogRow> rows;
  if (resumed) {
    load_weights(*resumed, module, resume_path(options.out));
    load_optimizer(*resumed, optimizer, resume_path(options.out));
    first_epoch = resumed->info.epoch;
    best = resumed->state.value("best_val_loss", best);
    spent = resumed->info.seconds;
    rows = rows_from_state(resumed->state);
    first_step = resumed->state.value("step", std::size_t{0});
    first_sum = resumed->state.value("loss_sum", 0.0);
    first_seen = resumed->state.value("seen", std::size_t{0});
    note("resumed at epoch " + std::to_string(first_epoch + 1) + " step " + std::to_string(first_step + 1) +
         " of " + std::to_string(options.epochs) + " epochs");
  }

  CheckpointInfo info;
  info.model = model_name(options.model);
  info.config = trainer->config();
  info.command = options.command;
  info.data = options.data.string();
  info.data_hash = data.hash;
  info.seed = options.seed;
  info.gopla_version = GOPLA_VERSION;
  info.torch_version = torch_version();
  info.epochs = options.epochs;
  info.samples = static_cast<std::int64_t>(trainer->size(false));
  info.parameters = count_parameters(module);

  TrainResult result;
  result.train_samples = static_cast<std::int64_t>(trainer->size(false));
  result.val_samples = static_cast<std::int64_t>(trainer->size(true));
  result.parameters = info.parameters;
  result.checkpoint = options.out;
  result.resume_file = resume_path(options.out);
  result.log_csv = log_path(options.out);
  result.best_val_loss = best;

  auto save_resume = [&](int epochs_done, std::size_t step, double sum, std::size_t seen) {
    if (!writer) return;
    CheckpointInfo r = info;
    r.epoch = epochs_done;
    r.resumable = true;
    r.seconds = spent + seconds_since(start);
    nlohmann::json state = state_of(rows, best, step, sum, seen);
    state["run"] = run;
    write_checkpoint(resume_path(options.out), r, module, &optimizer, state);
  };

  const std::size_t train_count = trainer->size(false);
  const std::size_t batches =
      (train_count + static_cast<std::size_t>(batch_size) - 1) / static_cast<std::size_t>(batch_size);
  const std::size_t world = static_cast<std::size_t>(group.world());
  const std::size_t steps = std::max<std::size_t>(1, batches / world);  // equal on every rank
  for (int epoch = first_epoch; epoch < options.epochs; ++epoch) {
    const auto epoch_start = Clock::now();
    const double lr = options.lr * std::pow(options.gamma, epoch / std::max(1, options.step_epochs));
    for (auto& group_options : optimizer.param_groups())
      static_cast<torch::optim::AdamOptions&>(group_options.options()).lr(lr);
    module.train();
    const std::uint64_t epoch_seed = options.seed * 1000003ULL + static_cast<std::uint64_t>(epoch) * 7919ULL;
    const std::vector<std::size_t> shuffled = permutation(train_count, epoch_seed);
    double sum = 0;
    std::size_t seen = 0, step = 0;
    if (epoch == first_epoch) step = first_step, sum = first_sum, seen = first_seen;
    for (; step < steps; ++step) {
      const std::size_t b = (step * world + static_cast<std::size_t>(group.rank())) % batches;
      std::vector<std::size_t> batch;
      for (std::size_t i = b * static_cast<std::size_t>(batch_size);
           i < std::min(train_count, (b + 1) * static_cast<std::size_t>(batch_size)); ++i)
        batch.push_back(shuffled[i]);
      optimizer.zero_grad();
      const torch::Tensor loss =
          trainer->loss(batch, false, epoch_seed + step * world + static_cast<std::size_t>(group.rank()) + 1);
      loss.backward();
      group.average_gradients(parameters);
      optimizer.step();
      sum += loss.item<double>();
      seen += batch.size();
      if (callbacks.on_step)
        callbacks.on_step({epoch + 1, options.epochs, static_cast<int>(step + 1), static_cast<int>(steps),
                           sum / static_cast<double>(step + 1),
                           static_cast<double>(seen * world) / std::max(seconds_since(epoch_start), 1e-9)});
      // Every rank must stop at the same step: rank 0's request decides.
      const bool stop =
          group.broadcast(callbacks.stop_requested && callbacks.stop_requested() ? 1.0 : 0.0) > 0.5;
      if (stop) {
        save_resume(epoch, step + 1, sum, seen);
        result.stopped = true;
        result.epochs_done = epoch;
        result.seconds = spent + seconds_since(start);
        return result;
      }
    }
    const double train_loss = group.mean(sum / static_cast<double>(steps));

    // Validation: fixed noise per example, so epochs compare.
    module.eval();
    double val_loss = train_loss;
    if (trainer->size(true) > 0) {
      torch::NoGradGuard no_grad;
      double total = 0;
      const std::size_t v = trainer->size(true);
      for (std::size_t i = 0; i < v; i += static_cast<std::size_t>(batch_size)) {
        std::vector<std::size_t> batch;
        for (std::size_t j = i; j < std::min(v, i + static_cast<std::size_t>(batch_size)); ++j)
          batch.push_back(j);
        total += trainer->loss(batch, true, options.seed + 17 + i).item<double>() *
                 static_cast<double>(batch.size());
      }
      val_loss = total / static_cast<double>(v);
      if (const std::string line = trainer->validation_note(); !line.empty()) note(line);
    }
    const double epoch_seconds = seconds_since(epoch_start);
    rows.push_back(
        {epoch + 1, train_loss, val_loss, lr, spent + seconds_since(start),
         static_cast<double>(steps * world * static_cast<std::size_t>(batch_size)) / epoch_seconds});
    const bool improved = val_loss < best;
    if (improved) best = val_loss;
    if (writer) {
      info.epoch = epoch + 1;
      info.train_loss = train_loss;
      info.val_loss = val_loss;
      info.seconds = spent + seconds_since(start);
      if (improved) write_checkpoint(options.out, info, module);
      write_log(log_path(options.out), rows);
    }
    save_resume(epoch + 1, 0, 0, 0);
    result.epochs_done = epoch + 1;
    result.last_train_loss = train_loss;
    result.last_val_loss = val_loss;
    result.best_val_loss = best;
    if (callbacks.on_epoch)
      callbacks.on_epoch(
          {epoch + 1, options.epochs, train_loss, val_loss, lr, rows.back().rate, epoch_seconds, improved});
  }
  result.seconds = spent + seconds_since(start);
  return result;
}

}  // namespace gopla::nn
