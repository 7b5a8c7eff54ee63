// gopla train mapper|planner|recogniser --data DIR --out FILE [--epochs N] [--batch B] [--lr LR] [--seed S]
//   [--val-split F] [--resume] [--limit N] [--threads N] [--config KEY=VALUE ...] [--plot FILE]:
// trains a learned stage on a `gopla datagen` folder with gopla::nn::train()
// (docs/training.md): a progress bar per epoch, a line per finished epoch,
// the loss curves redrawn as a PNG after each, Ctrl-C saving a resumable
// state (exit 130), a summary at the end. Under WORLD_SIZE > 1 only rank 0
// prints and plots.
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "app.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/nn/training.hpp"
#include "gopla/placement/affordance_maps.hpp"
#include "output_files.hpp"
#include "progress.hpp"
#include "segment_views.hpp"
#include "training_plot.hpp"

namespace gopla::app {
namespace {

namespace fs = std::filesystem;

// Exit status after a Ctrl-C: 128 + SIGINT, as a shell reports it.
constexpr int kInterrupted = 130;

struct TrainArgs {
  std::string model, data, out, plot, segments;
  int epochs = 10, batch = 0, threads = 0, limit = 0;
  double lr = 1e-4, val_split = 0.1;
  std::uint64_t seed = 0;
  bool resume = false, limited = false, lr_given = false;
  std::vector<std::string> configs;
};

// Only rank 0 of a data-parallel run speaks and draws.
bool is_rank_zero() {
  const char* rank = std::getenv("RANK");
  return rank == nullptr || *rank == '\0' || std::string(rank) == "0";
}

nn::ModelKind model_of(const std::string& word) {
  if (word == "mapper") return nn::ModelKind::Mapper;
  if (word == "planner") return nn::ModelKind::Planner;
  if (word == "recogniser") return nn::ModelKind::Recogniser;
  throw InputError("gopla train: unknown model '" + word +
                   "': the accepted words are mapper, planner and recogniser");
}

// --config KEY=VALUE: numbers, true / false and [lists] as JSON, anything else as a string.
nlohmann::json config_of(const std::vector<std::string>& items) {
  nlohmann::json config = nlohmann::json::object();
  for (const std::string& item : items) {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("--config '" + item + "': expected KEY=VALUE (e.g. width=32)");
    const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    const nlohmann::json parsed = nlohmann::json::parse(value, nullptr, false);
    const bool literal =
        !parsed.is_discarded() && (parsed.is_number() || parsed.is_boolean() || parsed.is_array());
    config[key] = literal ? parsed : nlohmann::json(value);
  }
  return config;
}

// An argument as the shell needs it to give it back unchanged.
std::string shell_word(const std::string& s) {
  const bool plain = !s.empty() && s.find_first_not_of(
                                       "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                       "0123456789-_=+./:,@%") == std::string::npos;
  if (plain) return s;
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string command_of(const std::vector<std::string>& argv) {
  std::string out;
  for (const std::string& a : argv) out += (out.empty() ? "" : " ") + shell_word(a);
  return out;
}

std::string clock_text(double seconds) {
  if (!(seconds >= 0) || seconds > 1e7) return "--";
  const auto s = static_cast<long>(seconds + 0.5);
  return s >= 3600 ? fmt::format("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60)
                   : fmt::format("{}:{:02}", s / 60, s % 60);
}

std::string loss_text(double v) {
  if (!std::isfinite(v)) return "--";
  if (v == 0) return "0";
  return std::abs(v) >= 1e-3 && std::abs(v) < 1e4 ? fmt::format("{:.4f}", v) : fmt::format("{:.3e}", v);
}

// Ctrl-C asks train() to stop at the next step and save its state; the
// handler resets itself, so a second Ctrl-C kills the process as usual.
std::atomic<bool> g_stop{false};
bool g_announce_stop = false;
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void on_interrupt(int /*signal*/) {
  g_stop.store(true);
  if (g_announce_stop) {
    static const char kText[] =
        "\ngopla train: stopping after this step and saving the state (Ctrl-C again to abort)\n";
    [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, kText, sizeof kText - 1);
  }
}

class InterruptGuard {
 public:
  explicit InterruptGuard(bool announce) {
    g_stop.store(false);
    g_announce_stop = announce;
    struct sigaction action {};
    action.sa_handler = &on_interrupt;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND;
    ::sigaction(SIGINT, &action, &previous_);
  }
  ~InterruptGuard() { ::sigaction(SIGINT, &previous_, nullptr); }
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  struct sigaction previous_ {};
};

// A bar per epoch, through the shared printer (progress.hpp).
class TrainProgress {
 public:
  explicit TrainProgress(bool enabled) : progress_(enabled) {}

  void step(const nn::StepReport& r) {
    const auto now = std::chrono::steady_clock::now();
    if (r.epoch != epoch_) {
      epoch_ = r.epoch;
      first_step_ = now;
      progress_.restart();
    }
    last_epoch_seen_ = r.epoch;
    // The rate from the steps after the first one of the epoch (the first may include loading).
    const double since_first = std::chrono::duration<double>(now - first_step_).count();
    const double eta = r.step > 1 ? since_first / (r.step - 1) * (r.steps - r.step) : -1;
    const double fraction = r.steps > 0 ? static_cast<double>(r.step) / r.steps : 1;
    const std::string counts = fmt::format("{}/{} loss {} {:.1f} samples/s ETA {}", r.step, r.steps,
                                           loss_text(r.loss), r.samples_per_second, clock_text(eta));
    // The epoch's end is not the bar's end: epoch() prints its own line after it.
    progress_.show(fraction, false, fmt::format("epoch {}/{}", r.epoch, r.epochs), counts,
                   fmt::format("epoch {}/{}: step {}", r.epoch, r.epochs, counts));
  }

  void epoch(const nn::EpochReport& r) {
    progress_.line(fmt::format("epoch {}/{}  train {}  val {}  lr {:.2e}  {:.1f} s{}", r.epoch, r.epochs,
                               loss_text(r.train_loss), loss_text(r.val_loss), r.lr, r.seconds,
                               r.best ? "  *best" : ""));
  }

  void note(const std::string& text) { progress_.line("train: " + text); }

  // A whole line, after clearing the bar if one is drawn.
  void line(const std::string& text) { progress_.line(text); }

  // Ends a drawn bar (before an error message or the summary).
  void clear() { progress_.clear(); }

  [[nodiscard]] int last_epoch_seen() const { return last_epoch_seen_; }

 private:
  Progress progress_;
  int epoch_ = -1, last_epoch_seen_ = 0;
  std::chrono::steady_clock::time_point first_step_{};
};

int run_train(const TrainArgs& args, const GlobalOptions& global) {
  nn::TrainOptions options;
  options.model = model_of(args.model);
  options.data = args.data;
  options.out = args.out;
  options.epochs = args.epochs;
  options.batch = args.batch;
  // The recogniser's small MLP learns at a larger step than the paper's networks.
  options.lr = args.lr_given || options.model != nn::ModelKind::Recogniser ? args.lr : 1e-3;
  options.seed = args.seed;
  options.val_split = args.val_split;
  options.resume = args.resume;
  if (args.limited) options.limit = args.limit;
  options.threads = args.threads;
  options.config = config_of(args.configs);
  options.command = command_of(global.argv);
  {
    std::error_code ec;
    if (fs::is_directory(options.out, ec))
      throw InputError("--out " + args.out + ": is a folder; name the checkpoint file (e.g. model.pt)");
    // The folders of --out and --plot are made when missing.
    check_output_folder(options.out.parent_path().string(), "--out");
    if (!args.plot.empty()) {
      const fs::path plot(args.plot);
      check_output_folder(plot.parent_path().string(), "--plot");
      if (fs::is_directory(plot, ec) || plot.extension() != ".png")
        throw InputError("--plot " + args.plot + ": expected a file ending in .png");
    }
  }
  // The recogniser learns a detector's segments when asked (segment_views.hpp).
  std::shared_ptr<Registry> registry;
  if (!args.segments.empty()) {
    if (options.model != nn::ModelKind::Recogniser)
      throw InputError("--segments is for `gopla train recogniser` only");
    registry = std::make_shared<Registry>();
    load_plugins(*registry, global);
    const fs::path pipeline = args.segments;
    (void)segment_views(*registry, pipeline);  // a bad pipeline fails before the data is read
    options.object_views = [registry, pipeline] { return segment_views(*registry, pipeline); };
  }
  // The planner trains on the coarse map the mappers compose (k-means, paper §IV).
  options.coarse_map = [](const Eigen::Matrix3Xd& points, const Eigen::VectorXd& fine) {
    return placement::compose_coarse(points, fine).values;
  };

  std::error_code ec;
  if (!fs::exists(options.data, ec))
    throw InputError(args.data + ": no such data set folder (make one with gopla datagen)");
  if (!fs::is_directory(options.data, ec))
    throw InputError(args.data + ": not a folder (gopla train reads a gopla datagen folder)");
  if (options.out.has_parent_path()) fs::create_directories(options.out.parent_path(), ec);
  if (fs::path(args.plot).has_parent_path()) fs::create_directories(fs::path(args.plot).parent_path(), ec);

  const bool rank_zero = is_rank_zero();
  const fs::path plot =
      args.plot.empty() ? fs::path(args.out).replace_extension(".png") : fs::path(args.plot);
  const std::string title = fmt::format("gopla train {}: {}", args.model, options.out.filename().string());
  const fs::path csv = nn::log_path(options.out);
  // A plot that cannot be drawn is worth a warning, not the training run.
  bool plot_warned = false;
  auto redraw = [&] {
    if (!rank_zero || !fs::exists(csv, ec)) return;
    try {
      write_training_plot(csv, plot, title);
    } catch (const std::exception& e) {
      if (!plot_warned && !global.quiet) spdlog::warn("training plot: {}", e.what());
      plot_warned = true;
    }
  };

  TrainProgress progress(rank_zero && !global.quiet);
  nn::TrainCallbacks callbacks;
  callbacks.on_step = [&](const nn::StepReport& r) { progress.step(r); };
  callbacks.on_epoch = [&](const nn::EpochReport& r) {
    progress.epoch(r);
    redraw();
  };
  callbacks.on_note = [&](const std::string& text) { progress.note(text); };
  callbacks.stop_requested = [] { return g_stop.load(); };

  nn::TrainResult result;
  {
    const InterruptGuard guard(rank_zero && !global.quiet);
    try {
      result = nn::train(options, callbacks);
    } catch (...) {
      progress.clear();
      throw;
    }
  }
  progress.clear();
  redraw();  // the last row too, whenever train() appends it
  if (!rank_zero) return result.stopped ? kInterrupted : kOk;

  if (result.stopped) {
    bool has_resume = false;
    for (const std::string& a : global.argv) has_resume = has_resume || a == "--resume";
    const int at = std::max(progress.last_epoch_seen(), result.epochs_done);
    std::fprintf(stderr, "stopped at epoch %d; resume with: %s%s\n", at, options.command.c_str(),
                 has_resume ? "" : " --resume");
    return kInterrupted;
  }
  if (!global.quiet) {
    std::cout << fmt::format(
        "trained {}: {} epochs in {:.1f} s, best val loss {} (last: train {}, val {})\n"
        "{} training and {} validation examples; {} parameters\n"
        "checkpoint: {}\nresume state: {}\nlog: {}\nplot: {}\n",
        args.model, result.epochs_done, result.seconds, loss_text(result.best_val_loss),
        loss_text(result.last_train_loss), loss_text(result.last_val_loss), result.train_samples,
        result.val_samples, result.parameters, result.checkpoint.string(), result.resume_file.string(),
        result.log_csv.string(), plot.string());
  }
  return kOk;
}

}  // namespace

Command add_train_command(CLI::App& app, const GlobalOptions& options) {
  auto args = std::make_shared<TrainArgs>();
  CLI::App* cmd = app.add_subcommand(
      "train", "train the learned mapper, planner or recogniser on a gopla datagen folder");
  cmd->add_option("model", args->model,
                  "mapper (the affordance network), planner (the pose diffusion) or recogniser (the "
                  "category of a segmented object)")
      ->required();
  cmd->add_option("--data", args->data, "a data set folder made by gopla datagen")->required();
  cmd->add_option("--out", args->out, "the best checkpoint (also OUT.resume and the CSV log beside it)")
      ->required();
  cmd->add_option("--epochs", args->epochs, "epochs (with --resume: the total, not more)")
      ->default_val(10)
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--batch", args->batch, "batch size; 0: the paper's (mapper 4, planner 32; recogniser 128)")
      ->default_val(0)
      ->check(CLI::Range(0, 1000000));
  cmd->add_option("--lr", args->lr, "Adam learning rate (StepLR x0.99 every 10 epochs); recogniser: 1e-3")
      ->default_val(1e-4)
      ->check(CLI::PositiveNumber);
  cmd->add_option("--seed", args->seed, "seed of the weights, the split and the batches")->default_val(0);
  cmd->add_option("--val-split", args->val_split, "fraction of the samples held out for validation")
      ->default_val(0.1)
      ->check(CLI::Range(0.0, 0.9));
  cmd->add_flag("--resume", args->resume, "continue from OUT.resume (after Ctrl-C or to train longer)");
  cmd->add_option("--limit", args->limit, "use only the first N samples")->check(CLI::Range(1, 1 << 30));
  cmd->add_option("--threads", args->threads,
                  "torch intra-op threads; 0: one (faster than more on small layers: docs/training.md)")
      ->default_val(0)
      ->check(CLI::Range(0, 1024));
  cmd->add_option("--config", args->configs,
                  "model configuration KEY=VALUE (repeatable; see docs/training.md), e.g. width=32");
  cmd->add_option("--segments", args->segments,
                  "recogniser: learn the segments of this pipeline's detector, matched to the truth "
                  "(pipelines/datagen/recogniser-segments.yaml), instead of the ground-truth masks");
  cmd->add_option("--plot", args->plot, "the loss curves' PNG (default: OUT with the extension .png)");
  cmd->callback([args, cmd] {
    args->limited = cmd->count("--limit") > 0;
    args->lr_given = cmd->count("--lr") > 0;
  });
  return [args, &options] { return run_train(*args, options); };
}

}  // namespace gopla::app
