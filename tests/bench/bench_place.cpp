// gopla-bench-place: the whole offline pipeline (pipelines/gopla-offline.yaml)
// on the crowded desk (data/demo/crowded-desk.yaml: 640x480, 12 objects),
// 80 hypotheses. Target: p50 < 100 ms on 2 cores. Reports the per-stage split
// as counters (ms, mean over the iterations). Run: build/bin/gopla-bench-place
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include <benchmark/benchmark.h>

#include "gopla/geometry/layout.hpp"
#include "gopla/geometry/scene_io.hpp"
#include "gopla/place/placer.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path& scene_dir() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / "gopla-bench-place-scene";
    const auto rendered = gopla::geometry::render_layout(
        gopla::geometry::read_layout(fs::path(GOPLA_SOURCE_DIR) / "data/demo/crowded-desk.yaml"));
    gopla::geometry::write_scene(rendered.scene, d);
    return d;
  }();
  return dir;
}

void run_place(benchmark::State& state, const std::string& instruction,
               const std::vector<gopla::Override>& sets) {
  gopla::PlacerOptions options;
  options.overrides = sets;
  // GOPLA_BENCH_UNTUNED=1 measures the glibc allocator as it comes (docs/performance.md).
  options.tune_allocator = std::getenv("GOPLA_BENCH_UNTUNED") == nullptr;
  gopla::Placer placer(fs::path(GOPLA_SOURCE_DIR) / "pipelines/gopla-offline.yaml", options);
  gopla::Request request;
  request.scene = scene_dir();
  request.object = "mug";
  request.instruction = instruction;
  (void)placer.place(request);  // warm: the Placer loads the object model once, like a robot's loop
  std::map<std::string, double> stage_ms;
  long placed = 0;
  for (auto _ : state) {
    const gopla::PlaceResult result = placer.place(request);
    placed += result.placed() ? 1 : 0;
    for (const auto& t : result.run.timings) stage_ms[t.id] += t.milliseconds;
    benchmark::DoNotOptimize(result);
  }
  for (const auto& [id, ms] : stage_ms)
    state.counters[id + "_ms"] = ms / static_cast<double>(state.iterations());
  state.counters["placed"] = static_cast<double>(placed) / static_cast<double>(state.iterations());
}

void BM_PlaceOffline(benchmark::State& state) {
  run_place(state, "put the mug in front of the bowl", {});
}
BENCHMARK(BM_PlaceOffline)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

void BM_PlaceOfflineBetween(benchmark::State& state) {
  run_place(state, "put the mug between the keyboard and the bottle", {});
}
BENCHMARK(BM_PlaceOfflineBetween)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

// The exact check with the point distances alone, beside BM_PlaceOffline
// (occupied_columns on): what the columns cost.
void BM_PlaceOfflinePointsOnly(benchmark::State& state) {
  run_place(state, "put the mug in front of the bowl", {{"plan.occupied_columns=false", 1}});
}
BENCHMARK(BM_PlaceOfflinePointsOnly)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

// Without the preference for table the camera saw, beside BM_PlaceOffline
// (seen_share 0.75): what measuring the footprints' seen share costs.
void BM_PlaceOfflineSeenOrNot(benchmark::State& state) {
  run_place(state, "put the mug in front of the bowl", {{"plan.seen_share=0", 1}});
}
BENCHMARK(BM_PlaceOfflineSeenOrNot)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

// The paper's V3 ablation: poses straight from the coarse map.
void BM_PlaceAffordanceSampler(benchmark::State& state) {
  run_place(state, "put the mug in front of the bowl", {{"plan.plugin=affordance_sampler", 1}});
}
BENCHMARK(BM_PlaceAffordanceSampler)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

// A real frame without labels (mOSD test62, 640x480, 14 objects): the detector
// of pipelines/gopla-real.yaml (LCCP + the recogniser) against LCCP alone.
// Issue 17's target: detect p50 <= 150 ms on 2 cores. The detect stage
// includes reading the PCD. Skipped where the shared data or libtorch is absent.
void run_real(benchmark::State& state, const std::string& pipeline) {
  const char* shared = std::getenv("GOPLA_SHARED_DATA");
  const fs::path data = shared != nullptr && *shared != '\0' ? fs::path(shared) : fs::path(GOPLA_SHARED_DATA);
  const fs::path frame = data / "real/mosd/test62.pcd";
  if (!fs::is_regular_file(frame)) {
    state.SkipWithError(("no shared data: " + frame.string()).c_str());
    return;
  }
  std::optional<gopla::Placer> placer;
  try {
    placer.emplace(fs::path(GOPLA_SOURCE_DIR) / pipeline, gopla::PlacerOptions{});
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());  // e.g. gopla-real.yaml in a build without libtorch
    return;
  }
  gopla::Request request;
  request.scene = frame;
  request.object = "mug";
  request.instruction = "put the mug in front of the bowl";
  (void)placer->place(request);
  double detect_ms = 0;
  for (auto _ : state) {
    const gopla::PlaceResult result = placer->place(request);
    for (const auto& t : result.run.timings)
      if (t.id == "detect") detect_ms += t.milliseconds;
    benchmark::DoNotOptimize(result);
  }
  state.counters["detect_ms"] = detect_ms / static_cast<double>(state.iterations());
}

void BM_RealFrameRecognised(benchmark::State& state) {
  run_real(state, "pipelines/gopla-real.yaml");
}
BENCHMARK(BM_RealFrameRecognised)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Repetitions(5)
    ->ReportAggregatesOnly();

void BM_RealFrameLccpOnly(benchmark::State& state) {
  run_real(state, "pipelines/gopla-offline-lccp.yaml");
}
BENCHMARK(BM_RealFrameLccpOnly)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Repetitions(5)
    ->ReportAggregatesOnly();

}  // namespace

BENCHMARK_MAIN();
