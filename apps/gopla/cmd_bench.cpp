// gopla bench --split syn-easy|syn-hard|real [--split ...] [--dataset DIR ...] --pipeline P [--pipeline Q
// ...]
//   [--cases N] [--seed S] [--jobs J] [--out report.json] [--markdown table.md] [--gallery DIR]
//   [--confusion FILE.png]:
// places every case of the splits with every pipeline and judges each pose
// (PA / PP / SR, docs/benchmark.md); prints the table in the paper's layout,
// the infeasible answers and the latency per stage.

#include <cstdio>
#include <fstream>
#include <iostream>
#include <thread>

#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "app.hpp"
#include "bench_gallery.hpp"
#include "confusion_picture.hpp"
#include "gopla/evaluation/report.hpp"
#include "gopla/evaluation/runner.hpp"
#include "gopla/evaluation/splits.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/kernel/plugin_loader.hpp"
#include "gopla/place/placer.hpp"
#include "output_files.hpp"
#include "progress.hpp"

namespace gopla::app {
namespace {

struct BenchArgs {
  std::vector<std::string> splits, pipelines, datasets;
  std::size_t cases = 0;
  std::vector<std::uint64_t> seeds;  // --seed, repeatable; {1} when none (set by the callback)
  int jobs = 0;
  std::string out, markdown, gallery, confusion, cache, data, cases_file;
  std::size_t gallery_size = 12;
  bool descriptors = false;
  std::string command_line;
};

// Generation and placement progress through the shared printer (progress.hpp).
class BenchProgressPrinter {
 public:
  explicit BenchProgressPrinter(std::string label) : label_(std::move(label)) {}

  void show(std::size_t done, std::size_t total, const std::string& unit, std::size_t successes = 0,
            bool with_successes = false) {
    const double fraction = total > 0 ? double(done) / double(total) : 1;
    const std::string tail =
        with_successes
            ? fmt::format("  SR so far {:.1f}%", done > 0 ? 100.0 * double(successes) / double(done) : 0.0)
            : "";
    const double seconds = progress_.seconds();
    progress_.show(fraction, done == total, label_,
                   fmt::format("{}/{} {}  {:.0f}s{}", done, total, unit, seconds, tail),
                   fmt::format("{}: {}/{} {}, {:.0f} s{}", label_, done, total, unit, seconds, tail));
  }

 private:
  std::string label_;
  Progress progress_;
};

int run_bench(const BenchArgs& args, const GlobalOptions& global) {
  if (args.pipelines.empty()) throw InputError("gopla bench needs at least one --pipeline");
  check_output_file(args.out, "--out");  // before minutes of placements
  check_output_file(args.markdown, "--markdown");
  check_output_file(args.confusion, "--confusion", {".png"});
  check_output_folder(args.gallery, "--gallery");
  tune_allocator_for_placement();
  const int jobs =
      args.jobs > 0 ? args.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const std::vector<std::uint64_t>& seeds = args.seeds;
  evaluation::SplitOptions split_options;
  split_options.cases = args.cases;
  split_options.jobs = jobs;
  split_options.cache = args.cache;
  split_options.data = args.data;
  split_options.real_cases = args.cases_file;

  Registry registry;
  load_plugins(registry, global);
  std::vector<evaluation::BenchCase> cases;
  for (const std::string& split : args.splits) {
    // Several seeds: one data set each, pooled into the split (case ids carry
    // the seed). The real split's cases are fixed: it is read once, with the first seed.
    const bool real = split == "real";
    const bool pooled = seeds.size() > 1 && !real;
    for (std::size_t k = 0; k < (real ? std::size_t{1} : seeds.size()); ++k) {
      split_options.seed = seeds[k];
      const std::string label = pooled ? fmt::format("{} seed {}", split, seeds[k]) : split;
      BenchProgressPrinter printer("generating " + label);
      std::vector<evaluation::BenchCase> more =
          evaluation::load_split(registry, split, split_options, [&](const evaluation::SplitProgress& p) {
            if (!global.quiet) printer.show(p.done, p.total, "samples");
          });
      if (!global.quiet) std::fprintf(stderr, "%s: %zu cases\n", label.c_str(), more.size());
      for (auto& c : more) {
        if (pooled) c.id = fmt::format("{}/seed{}/{}", split, seeds[k], c.id.substr(split.size() + 1));
        cases.push_back(std::move(c));
      }
    }
  }
  // A user's own generated data set (gopla datagen) is a split named after its folder.
  std::vector<std::string> columns = args.splits;
  for (const std::string& dataset : args.datasets) {
    const std::string folder = std::filesystem::path(dataset).lexically_normal().filename().string();
    const std::string column = folder.empty() ? dataset : folder;
    std::vector<evaluation::BenchCase> more = evaluation::read_generated_cases(dataset, column, args.cases);
    if (!global.quiet) std::fprintf(stderr, "%s: %zu cases\n", dataset.c_str(), more.size());
    columns.push_back(column);
    for (auto& c : more) cases.push_back(std::move(c));
  }
  if (columns.empty()) throw InputError("gopla bench needs a --split or a --dataset");
  if (cases.empty()) throw InputError("the splits hold no case");

  std::vector<std::filesystem::path> pipelines(args.pipelines.begin(), args.pipelines.end());
  evaluation::RunBenchOptions run_options;
  run_options.jobs = jobs;
  run_options.descriptors = args.descriptors;
  BenchProgressPrinter printer("bench");
  const std::vector<evaluation::PipelineRun> runs =
      evaluation::run_bench(cases, pipelines, run_options, [&](const evaluation::BenchProgress& p) {
        if (!global.quiet) printer.show(p.done, p.total, "placements", p.successes, true);
      });

  std::string table = evaluation::markdown_table(runs, columns);
  // The detectors' instances against the real frames' labels (docs/benchmark.md).
  if (const std::string segmentation = evaluation::segmentation_markdown(runs); !segmentation.empty())
    table +=
        "\nSegmentation (class-agnostic, against the labels: the real frames', the generated scenes' "
        "masks):\n\n" +
        segmentation;
  if (const std::string recognition = evaluation::recognition_markdown(runs); !recognition.empty())
    table +=
        "\nNames of the labelled objects (against objects.yaml; a missed object is wrong):\n\n" + recognition;
  if (const std::string colours = evaluation::colour_markdown(runs); !colours.empty())
    table +=
        "\nColour names of the real frames' objects (against data/bench/real_colours.yaml, objects found at "
        "IoU ≥ 0.5):\n\n" +
        colours;
  std::cout << table;
  for (const evaluation::PipelineRun& run : runs) {
    const evaluation::Rates all = evaluation::rates_of(run.outcomes);
    std::string latency;
    for (const evaluation::StageLatency& l : evaluation::latency_of(run.outcomes))
      latency += fmt::format("{}{} {:.0f}/{:.0f}", latency.empty() ? "" : ", ", l.stage, l.p50, l.p90);
    std::cout << fmt::format("\n{}: {} cases, {} placed, {} infeasible, {} errors; ms p50/p90: {}\n",
                             run.name, all.cases, all.placed, all.infeasible, all.errors, latency);
    std::string reasons;
    for (const auto& [reason, n] : evaluation::failure_counts(run.outcomes))
      reasons += fmt::format("{}{} {}", reasons.empty() ? "" : ", ", reason, n);
    if (!reasons.empty()) std::cout << "  failures: " << reasons << "\n";
    for (const evaluation::CaseOutcome& o : run.outcomes)
      if (!o.placed()) std::cout << fmt::format("  {} {}: {}\n", o.case_id, o.status, o.note.substr(0, 160));
  }
  evaluation::ReportInfo info;
  info.splits = columns;
  info.seeds = seeds;
  info.cases_requested = args.cases;
  info.command = args.command_line;
  if (!args.out.empty())
    write_text_atomically(
        args.out,
        evaluation::report_json(runs, info).dump(1, ' ', false, nlohmann::json::error_handler_t::replace) +
            "\n");
  if (!args.markdown.empty()) write_text_atomically(args.markdown, table);
  if (!args.confusion.empty()) {
    const std::size_t panels = write_confusion_picture(runs, args.confusion);
    if (!global.quiet && panels > 0)
      std::fprintf(stderr, "confusion: %zu panels in %s\n", panels, args.confusion.c_str());
    if (!global.quiet && panels == 0) std::fprintf(stderr, "confusion: no pipeline named real objects\n");
  }
  if (!args.gallery.empty()) {
    const std::size_t pictures = write_bench_gallery(cases, runs, args.gallery, args.gallery_size);
    if (!global.quiet) std::fprintf(stderr, "gallery: %zu pictures in %s\n", pictures, args.gallery.c_str());
  }
  return kOk;
}

}  // namespace

Command add_bench_command(CLI::App& app, const GlobalOptions& options) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand("bench", "score pipelines on the benchmark splits (PA / PP / SR)");
  cmd->add_option("--split", args->splits, "syn-easy, syn-hard or real (repeatable: one table over several)")
      ->check(CLI::IsMember(evaluation::split_names()));
  cmd->add_option("--dataset", args->datasets,
                  "a data set made by gopla datagen, as one more split named after its folder (repeatable)")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--pipeline", args->pipelines, "a placement pipeline YAML (repeatable: one row each)")
      ->required()
      ->check(pipeline_file());
  cmd->add_option("--cases", args->cases, "cases per split (0: synthetic 100, real all of them)")
      ->default_val(0);
  cmd->add_option("--seed", args->seeds,
                  "synthetic splits: the generator's seed, repeatable (one data set per seed, pooled); "
                  "real: which cases when fewer (the first seed). Default 1");
  cmd->add_option("--jobs,-j", args->jobs, "cases placed in parallel; 0: one per core")
      ->default_val(0)
      ->check(CLI::Range(0, 256));
  cmd->add_option("--out", args->out, "write the JSON report (every case's outcome) here");
  cmd->add_option("--markdown", args->markdown, "write the table (GitHub markdown) here");
  cmd->add_option("--confusion", args->confusion,
                  "draw the real frames' recognition confusion (true against given classes) into this PNG");
  cmd->add_flag("--descriptors", args->descriptors,
                "put each found object's descriptor (the recogniser's input) and guesses into the --out "
                "report, to compare generated and real segments per category");
  cmd->add_option("--gallery", args->gallery, "write pictures of the worst failures into this folder");
  cmd->add_option("--gallery-size", args->gallery_size, "failures pictured per pipeline")->default_val(12);
  cmd->add_option("--cache", args->cache,
                  "where synthetic splits are generated (default ~/.cache/gopla/bench)");
  cmd->add_option(
      "--data", args->data,
      "the shared data folder (real/mosd, meshes/ycb); default $GOPLA_SHARED_DATA or ../shared/data");
  cmd->add_option("--cases-file", args->cases_file, "the real split's cases (default data/bench/real.yaml)");
  cmd->callback([args] {
    if (args->seeds.empty()) args->seeds = {1};  // the development seed
    args->command_line = "gopla bench";
    for (const std::string& s : args->splits) args->command_line += " --split " + s;
    for (const std::string& d : args->datasets) args->command_line += " --dataset " + d;
    for (const std::string& p : args->pipelines) args->command_line += " --pipeline " + p;
    if (args->cases > 0) args->command_line += fmt::format(" --cases {}", args->cases);
    for (const std::uint64_t seed : args->seeds) args->command_line += fmt::format(" --seed {}", seed);
  });
  return [args, &options] { return run_bench(*args, options); };
}

}  // namespace gopla::app
