// What judging costs in `gopla bench` (core/evaluation): building a case's
// ground truth (a demonstration layout's meshes; a real frame's cloud) and
// judging one placed pose against it (PA + PP). The real-frame benchmarks
// need the shared data and are skipped without it.
#include <filesystem>

#include <benchmark/benchmark.h>

#include "gopla/evaluation/ground_truth.hpp"
#include "gopla/geometry/layout.hpp"
#include "gopla/geometry/procedural.hpp"
#include "gopla/geometry/scene_io.hpp"

namespace {

namespace fs = std::filesystem;
using gopla::evaluation::GroundTruth;

const fs::path kLayout = fs::path(GOPLA_SOURCE_DIR) / "data" / "demos" / "office-desk-left.yaml";
const fs::path kMosd = fs::path(GOPLA_SHARED_DATA) / "real" / "mosd";

gopla::Plan left_of(int anchor) {
  gopla::Plan p;
  p.anchor_id = anchor;
  p.relation = gopla::Relation::Left;
  return p;
}

// The mug 15 cm to the left of the first anchor, resting on the support.
Eigen::Matrix4d mug_left_of(const GroundTruth& truth, int anchor) {
  const gopla::geometry::Footprint* f = truth.footprint(anchor);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(f->lower.x() - 0.15, f->center.y(), 0);
  return (truth.T_frame_camera().inverse() * T).matrix();
}

void BM_GroundTruthLayout(benchmark::State& state) {
  const gopla::geometry::Layout layout = gopla::geometry::read_layout(kLayout);
  for (auto _ : state) benchmark::DoNotOptimize(GroundTruth::from_layout(layout));
}
BENCHMARK(BM_GroundTruthLayout)->Unit(benchmark::kMillisecond);

void BM_JudgeLayout(benchmark::State& state) {
  const gopla::geometry::Layout layout = gopla::geometry::read_layout(kLayout);
  const GroundTruth truth = GroundTruth::from_layout(layout);
  const int anchor = layout.objects.front().id;
  const gopla::Mesh mug = gopla::geometry::make_procedural_mesh("mug", 0);
  const Eigen::Matrix4d T = mug_left_of(truth, anchor);
  for (auto _ : state) benchmark::DoNotOptimize(truth.judge(mug, T, {left_of(anchor)}));
}
BENCHMARK(BM_JudgeLayout)->Unit(benchmark::kMillisecond);

gopla::Scene real_frame() {
  gopla::geometry::SceneReadOptions read;
  read.objects_file = kMosd / "objects.yaml";
  return gopla::geometry::read_scene(kMosd / "test57.pcd", read);  // 16 objects
}

void BM_GroundTruthReal(benchmark::State& state) {
  if (!fs::is_directory(kMosd)) return state.SkipWithError("shared data absent (GOPLA_SHARED_DATA)");
  const gopla::Scene scene = real_frame();
  for (auto _ : state) benchmark::DoNotOptimize(GroundTruth::from_scene(scene));
}
BENCHMARK(BM_GroundTruthReal)->Unit(benchmark::kMillisecond);

void BM_JudgeReal(benchmark::State& state) {
  if (!fs::is_directory(kMosd)) return state.SkipWithError("shared data absent (GOPLA_SHARED_DATA)");
  const GroundTruth truth = GroundTruth::from_scene(real_frame());
  const gopla::Mesh mug = gopla::geometry::make_procedural_mesh("mug", 0);
  const Eigen::Matrix4d T = mug_left_of(truth, 2);
  for (auto _ : state) benchmark::DoNotOptimize(truth.judge(mug, T, {left_of(2)}));
}
BENCHMARK(BM_JudgeReal)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
