// gopla datagen --pipeline P --out DIR --samples N --seed S [--jobs J] [--shard I/N] [--set ...]:
// runs a data-generation pipeline (pipelines/datagen/*.yaml) into a data set
// folder (core/datagen/include/gopla/datagen/dataset.hpp), with a progress
// bar on a terminal and plain progress lines otherwise. Under mpirun (the
// GOPLA_MPI build) the shard is the rank and rank 0 merges the index.

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <thread>

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "app.hpp"
#include "datagen_mpi.hpp"
#include "gopla/datagen/dataset.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/kernel/plugin_loader.hpp"
#include "progress.hpp"

namespace gopla::app {
namespace {

struct DatagenArgs {
  std::string pipeline, out, shard;
  std::uint64_t samples = 0, seed = 0;
  int jobs = 0;
  int max_attempts = 8;
  std::vector<std::string> sets;
  bool json = false;
};

// The data set's progress through the shared printer (progress.hpp).
class ProgressPrinter {
 public:
  explicit ProgressPrinter(std::string label) : label_(std::move(label)) {}

  void operator()(const datagen::DatasetProgress& p) {
    const double made = static_cast<double>(p.done - p.skipped);
    const double rate = p.seconds > 0 ? made / p.seconds : 0;
    const double left = static_cast<double>(p.total - p.done);
    const std::string eta = rate > 0 ? duration_text(left / rate) : "--";
    const double fraction = p.total > 0 ? static_cast<double>(p.done) / static_cast<double>(p.total) : 1;
    const std::string counts = fmt::format("{}/{}  {:.1f} samples/s  ETA {}{}", p.done, p.total, rate, eta,
                                           p.failed > 0 ? fmt::format("  failed {}", p.failed) : "");
    const std::string line =
        fmt::format("{}: {}/{} samples ({} written, {} already there, {} failed), {:.1f} samples/s, ETA {}",
                    label_, p.done, p.total, p.written, p.skipped, p.failed, rate, eta);
    progress_.show(fraction, p.done == p.total, label_, counts, line);
  }

 private:
  std::string label_;
  Progress progress_;
};

nlohmann::json report_json(const datagen::DatasetReport& r) {
  nlohmann::json stages = nlohmann::json::object();
  for (const auto& [id, ms] : r.stage_milliseconds)
    stages[id] = r.written > 0 ? ms / static_cast<double>(r.written) : 0.0;
  return {
      {"samples", r.total},
      {"written", r.written},
      {"skipped", r.skipped},
      {"failed", r.failed},
      {"retries", r.retries},
      {"seconds", r.seconds},
      {"samples_per_second", r.seconds > 0 ? static_cast<double>(r.written) / r.seconds : 0.0},
      {"ms_per_sample_by_stage", stages},
      {"ms_per_sample_writing", r.written > 0 ? r.write_milliseconds / static_cast<double>(r.written) : 0.0},
      {"index", r.index.string()}};
}

int run_datagen(const DatagenArgs& args, const GlobalOptions& global) {
  datagen::DatasetOptions options;
  options.pipeline = args.pipeline;
  options.out = args.out;
  options.samples = args.samples;
  options.seed = args.seed;
  options.jobs =
      args.jobs > 0 ? args.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  options.max_attempts = args.max_attempts;
  options.overrides = overrides_from(args.sets);
  if (!args.shard.empty()) options.shard = datagen::Shard::parse(args.shard);

  const MpiSession mpi;
  if (mpi.size() > 1) {
    if (!args.shard.empty())
      throw InputError("--shard cannot be combined with mpirun: the rank is the shard");
    options.shard = {static_cast<std::uint64_t>(mpi.rank()), static_cast<std::uint64_t>(mpi.size())};
  }
  Registry registry;
  load_plugins(registry, global);
  std::string label = "datagen";
  if (options.shard.count > 1) label += fmt::format(" {}/{}", options.shard.index, options.shard.count);
  ProgressPrinter printer(label);
  std::function<void(const datagen::DatasetProgress&)> progress;
  if (!global.quiet) progress = std::ref(printer);
  datagen::DatasetReport report;
  try {
    report = datagen::generate_dataset(registry, options, progress);
  } catch (...) {
    mpi.abort_others();
    throw;
  }
  if (mpi.size() > 1) {
    mpi.barrier();
    if (mpi.rank() == 0) report.index = datagen::merge_shard_indexes(options.out);
  }
  if (mpi.rank() != 0) return kOk;
  const nlohmann::json summary = report_json(report);
  if (args.json) {
    std::cout << summary.dump(2) << '\n';
  } else if (!global.quiet) {
    std::cout << fmt::format(
        "{} samples written, {} already there, {} failed ({} retries) in {:.1f} s: "
        "{:.1f} samples/s; index {}\n",
        report.written, report.skipped, report.failed, report.retries, report.seconds,
        summary["samples_per_second"].get<double>(), report.index.string());
    std::string split;
    for (const auto& [id, ms] : summary["ms_per_sample_by_stage"].items())
      split += fmt::format("{}{} {:.1f}", split.empty() ? "" : ", ", id, ms.get<double>());
    std::cout << "ms per sample (one job's time): " << split
              << fmt::format(", write {:.1f}\n", summary["ms_per_sample_writing"].get<double>());
  }
  return report.failed > 0 && report.written + report.skipped == 0 ? kInfeasible : kOk;
}

}  // namespace

// Beyond any data set one machine makes (3000 samples take two minutes on two cores).
constexpr std::uint64_t kMaxSamples = 100000000;

Command add_datagen_command(CLI::App& app, const GlobalOptions& options) {
  auto args = std::make_shared<DatagenArgs>();
  CLI::App* cmd =
      app.add_subcommand("datagen", "generate a synthetic placement data set with a data pipeline");
  cmd->add_option("--pipeline", args->pipeline,
                  "data-generation pipeline YAML or name (pipelines/datagen/*.yaml, e.g. datagen/default)")
      ->required()
      ->check(pipeline_file());
  cmd->add_option("--out", args->out, "data set folder (created; a rerun resumes)")->required();
  // CLI11 reads "-1" into an unsigned as 2^64 - 1 (then the run never ends): a range, checked on the text.
  cmd->add_option("--samples", args->samples, "number of samples (1 to 100000000)")
      ->required()
      ->check(CLI::Range(std::uint64_t{1}, kMaxSamples, "1 to 100000000"))
      ->check(CLI::Validator(
          [](const std::string& text) {
            return text.find('-') == std::string::npos ? std::string() : "must not be negative, got " + text;
          },
          "", "non-negative"));
  cmd->add_option("--seed", args->seed, "data set seed (same seed and arguments: same bytes)")
      ->default_val(0);
  cmd->add_option("--jobs,-j", args->jobs,
                  "samples made in parallel; 0: one per core (the output is the same)")
      ->default_val(0)
      ->check(CLI::Range(0, 256));
  cmd->add_option("--shard", args->shard, "make only shard I of N (I/N, from 0): sample i with i mod N == I");
  cmd->add_option("--max-attempts", args->max_attempts, "tries per sample before it is listed as failed")
      ->default_val(8)
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--set", args->sets, "override STAGE.PARAM=VALUE (repeatable)");
  cmd->add_flag("--json", args->json, "print the run's summary as JSON");
  return [args, &options] { return run_datagen(*args, options); };
}

}  // namespace gopla::app
