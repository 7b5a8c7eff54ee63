// End-to-end data generation (pipelines/datagen/gopla.yaml): samples per
// second with rendering, noise, refinement, labels and writing, on 1 and 2
// jobs, with the per-stage split and the process's peak memory as counters.
// Target (issue 4): >= 20 samples/s on the 2-core machine, peak < 1 GB.
//   build/bin/gopla-bench-datagen --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "gopla/datagen/dataset.hpp"
#include "gopla/kernel/plugin_loader.hpp"

namespace {

namespace fs = std::filesystem;

const gopla::Registry& registry() {
  static const gopla::Registry r = [] {
    gopla::Registry reg;
    gopla::PluginLoader(reg).load_search_path();
    return reg;
  }();
  return r;
}

double peak_rss_mb() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0;
}

void BM_Datagen(benchmark::State& state) {
  const auto jobs = static_cast<int>(state.range(0));
  constexpr std::uint64_t kSamples = 40;
  const fs::path root = fs::temp_directory_path() / ("gopla-bench-datagen-" + std::to_string(::getpid()));
  std::uint64_t seed = 1;
  std::map<std::string, double> stage_ms;
  std::uint64_t written = 0;
  for (auto _ : state) {
    state.PauseTiming();
    fs::remove_all(root);
    state.ResumeTiming();
    gopla::datagen::DatasetOptions o;
    o.pipeline = fs::path(GOPLA_SOURCE_DIR) / "pipelines/datagen/gopla.yaml";
    o.out = root;
    o.samples = kSamples;
    o.seed = seed++;
    o.jobs = jobs;
    const gopla::datagen::DatasetReport r = gopla::datagen::generate_dataset(registry(), o);
    written += r.written;
    for (const auto& [id, ms] : r.stage_milliseconds) stage_ms[id] += ms;
    stage_ms["write"] += r.write_milliseconds;
  }
  fs::remove_all(root);
  state.SetItemsProcessed(static_cast<std::int64_t>(written));  // items_per_second = samples/s
  for (const auto& [id, ms] : stage_ms)
    state.counters["ms_" + id] = written > 0 ? ms / static_cast<double>(written) : 0;
  state.counters["peak_rss_MB"] = peak_rss_mb();
}
BENCHMARK(BM_Datagen)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
