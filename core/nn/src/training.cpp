// The training loop of `gopla train` (training.hpp): the split, the epochs and
// their batches, validation, the log and the resume state. What each model
// adds (its examples, its loss) is its Trainer (trainer.hpp).
#include "gopla/nn/training.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "checkpoint_io.hpp"
#include "distributed.hpp"
#include "gopla/kernel/error.hpp"
#include "model_impls.hpp"
#include "permutation.hpp"
#include "trainer.hpp"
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

// One line of the CSV log.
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
  const std::function<void(const std::string&)> note = [&](const std::string& text) {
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

  const std::unique_ptr<Trainer> trainer =
      make_trainer(options.model, {options, config_json, data, is_val, std::min(cores, 4), note});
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