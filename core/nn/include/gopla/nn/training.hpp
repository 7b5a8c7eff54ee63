// `gopla train`: the training loop of the learned stages on a generated data
// set (docs/training.md). Adam with a StepLR schedule (paper: lr 1e-4, ×0.99
// every 10 epochs), a validation split, the best checkpoint kept at `out`, the
// last state in `out` + ".resume" (written on a stop request too), a CSV log
// of the curves. Data-parallel over processes when WORLD_SIZE > 1 (c10d,
// Gloo): every rank reads its shard of the batches, gradients are averaged,
// rank 0 writes the files.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "gopla/nn/recogniser.hpp"

namespace gopla::nn {

enum class ModelKind { Mapper, Planner, Recogniser };

// "mapper", "planner", "recogniser": the checkpoints' model names.
[[nodiscard]] const char* model_name(ModelKind model);

// One object of a generated scene as the recogniser learns it: the shape
// descriptor of its points and its category ("object": a segment that is no
// whole object, a fragment or several merged).
struct ObjectView {
  int id = 0;
  std::string category;
  long points = 0;
  std::vector<float> descriptor;
};
// Extra views of each object with its lower part hidden (hidden_bottom.hpp):
// `views` copies of its points above a cut drawn uniformly between `lowest`
// and `highest` of its height range.
struct HiddenBottom {
  int views = 0;           // extra views per object; 0: none
  double lowest = 0.2;     // the cut, as a share of the height range, at least
  double highest = 0.6;    // and at most
  std::uint64_t seed = 0;  // with the sample's name and the object's id: the same cuts every run
  int min_points = 100;    // a cut view with fewer points is left out
};
// The objects of one sample's scene folder (with their hidden-bottom copies
// when asked); made once per reading thread.
using ObjectViews =
    std::function<std::vector<ObjectView>(const std::filesystem::path& sample_dir, const HiddenBottom& how)>;

struct TrainOptions {
  ModelKind model = ModelKind::Mapper;
  std::filesystem::path data;  // a `gopla datagen` folder
  std::filesystem::path out;   // the best checkpoint; also out.resume, out.csv
  int epochs = 10;
  int batch = 0;  // 0: the paper's (mapper 4, planner 32; recogniser 128)
  double lr = 1e-4;
  double gamma = 0.99;   // StepLR factor
  int step_epochs = 10;  // StepLR period
  std::uint64_t seed = 0;
  double val_split = 0.1;    // fraction of samples held out (by sample, not by plan)
  bool resume = false;       // continue from out.resume
  std::optional<int> limit;  // use only the first N samples
  int threads = 0;           // torch intra-op threads (0: one; more processes scale better)
  nlohmann::json config = nlohmann::json::object();  // model config overrides
  std::string command;                               // recorded in the checkpoint
  // The planner's coarse map of a training scene from its fine map (the
  // mapper's composition, plugins::compose_coarse, is passed in by the caller:
  // core does not depend on plugins). Unset: the label's shape around the
  // points of the top 20 % of the fine map, R = 0.1 m.
  using CoarseMap =
      std::function<Eigen::VectorXd(const Eigen::Matrix3Xd& points, const Eigen::VectorXd& fine)>;
  CoarseMap coarse_map;
  // The recogniser's objects: unset, each object's ground-truth mask; set
  // (by the command, which can run a detector plugin), the segments of a
  // detector matched to the truth. Called once per reading thread.
  std::function<ObjectViews()> object_views;
};

struct StepReport {
  int epoch = 0, epochs = 0;  // 1-based epoch
  int step = 0, steps = 0;    // 1-based step within the epoch (this rank)
  double loss = 0;            // running mean of the epoch so far
  double samples_per_second = 0;
};

struct EpochReport {
  int epoch = 0, epochs = 0;
  double train_loss = 0, val_loss = 0, lr = 0;
  double samples_per_second = 0, seconds = 0;
  bool best = false;  // val loss improved: `out` was written
};

struct TrainCallbacks {
  std::function<void(const StepReport&)> on_step;
  std::function<void(const EpochReport&)> on_epoch;
  std::function<void(const std::string&)> on_note;  // "loaded 400 samples", "resumed at epoch 3"
  std::function<bool()> stop_requested;             // polled between steps (Ctrl-C)
};

struct TrainResult {
  int epochs_done = 0;
  double best_val_loss = 0, last_train_loss = 0, last_val_loss = 0;
  bool stopped = false;  // a stop request ended it; out.resume holds the state
  std::int64_t train_samples = 0, val_samples = 0, parameters = 0;
  double seconds = 0;
  std::filesystem::path checkpoint, resume_file, log_csv;
};

// Throws InputError for a bad data set, option or resume file; Error otherwise.
TrainResult train(const TrainOptions& options, const TrainCallbacks& callbacks = {});

// The path of the resumable state and of the CSV log next to `out`.
[[nodiscard]] std::filesystem::path resume_path(const std::filesystem::path& out);
[[nodiscard]] std::filesystem::path log_path(const std::filesystem::path& out);

// The default batch size of a model (paper: mapper 4, planner 32; recogniser 128).
[[nodiscard]] int default_batch(ModelKind model);

}  // namespace gopla::nn
