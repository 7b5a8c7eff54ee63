// Benchmarks of the scene layer: back-projection, down-sampling, plane fit.
// Targets on the 2-core machine: BM_BackProject 3 ms, BM_FarthestPointSample 15 ms.
#include <cmath>
#include <filesystem>
#include <random>

#include <benchmark/benchmark.h>

#include "gopla/geometry/backproject.hpp"
#include "gopla/geometry/sampling.hpp"
#include "gopla/geometry/scene_io.hpp"
#include "gopla/geometry/support.hpp"

namespace {

using gopla::Frame;

// A 640x480 Kinect-like frame of a table seen from 1 m above at 45°, with a
// few boxes on it (every pixel valid), colour and instance ids.
Frame synthetic_tabletop() {
  Frame frame;
  frame.camera = {525, 525, 319.5, 239.5, 640, 480};
  frame.depth = gopla::DepthImage(640, 480);
  frame.rgb = gopla::RgbImage(640, 480, 3);
  frame.instances = gopla::InstanceImage(640, 480);
  const Eigen::Vector3d normal = Eigen::Vector3d(0, -1, -1).normalized();
  const double offset = 1.0;
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      const Eigen::Vector3d ray = frame.camera.unproject(u, v, 1.0);
      double z = -offset / normal.dot(ray);
      const int box = (u / 128) + 5 * (v / 160);
      const bool on_box = (u % 128) > 40 && (u % 128) < 100 && (v % 160) > 60 && (v % 160) < 130;
      if (on_box) z -= 0.04 + 0.01 * (box % 5);
      frame.depth.at(u, v) = static_cast<std::uint16_t>(std::lround(z * 1000));
      frame.instances.at(u, v) = static_cast<std::uint16_t>(on_box ? 2 + box : 1);
      for (int c = 0; c < 3; ++c) frame.rgb.at(u, v, c) = static_cast<std::uint8_t>((u + v + 60 * c) & 0xFF);
    }
  }
  return frame;
}

Eigen::Matrix3Xf tabletop_points(Eigen::Index count) {
  const gopla::PointCloud cloud = gopla::geometry::backproject(synthetic_tabletop());
  return cloud.xyz.leftCols(std::min(count, cloud.size()));
}

void BM_BackProject(benchmark::State& state) {
  const Frame frame = synthetic_tabletop();
  for (auto _ : state) benchmark::DoNotOptimize(gopla::geometry::backproject(frame));
  state.SetItemsProcessed(state.iterations() * 640 * 480);
}
BENCHMARK(BM_BackProject)->Unit(benchmark::kMillisecond);

// 300k points of the synthetic tabletop -> 2048 samples (DESIGN §7).
void BM_FarthestPointSample(benchmark::State& state) {
  const Eigen::Matrix3Xf points = tabletop_points(300000);
  for (auto _ : state) benchmark::DoNotOptimize(gopla::geometry::farthest_point_sample(points, 2048));
}
BENCHMARK(BM_FarthestPointSample)->Unit(benchmark::kMillisecond);

// The hard case for block pruning: 300k points filling a cube.
void BM_FarthestPointSampleCube(benchmark::State& state) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> uniform(-0.5f, 0.5f);
  Eigen::Matrix3Xf points(3, 300000);
  for (Eigen::Index i = 0; i < points.cols(); ++i) points.col(i) << uniform(rng), uniform(rng), uniform(rng);
  for (auto _ : state) benchmark::DoNotOptimize(gopla::geometry::farthest_point_sample(points, 2048));
}
BENCHMARK(BM_FarthestPointSampleCube)->Unit(benchmark::kMillisecond);

// A real mOSD frame (skipped where the shared data is absent).
void BM_FarthestPointSampleReal(benchmark::State& state) {
  const std::filesystem::path file = std::filesystem::path(GOPLA_SHARED_DATA) / "real/mosd/test50.pcd";
  if (!std::filesystem::exists(file)) {
    state.SkipWithError("shared data absent");
    return;
  }
  const gopla::Scene scene = gopla::geometry::read_scene(file);
  for (auto _ : state)
    benchmark::DoNotOptimize(gopla::geometry::farthest_point_sample(scene.cloud.xyz, 2048));
  state.counters["points"] = static_cast<double>(scene.cloud.size());
}
BENCHMARK(BM_FarthestPointSampleReal)->Unit(benchmark::kMillisecond);

void BM_VoxelDownsample(benchmark::State& state) {
  gopla::PointCloud cloud = gopla::geometry::backproject(synthetic_tabletop());
  for (auto _ : state) benchmark::DoNotOptimize(gopla::geometry::voxel_downsample(cloud, 0.01f));
}
BENCHMARK(BM_VoxelDownsample)->Unit(benchmark::kMillisecond);

void BM_FitSupportPlane(benchmark::State& state) {
  const gopla::PointCloud cloud = gopla::geometry::backproject(synthetic_tabletop());
  for (auto _ : state) benchmark::DoNotOptimize(gopla::geometry::fit_support_plane(cloud));
}
BENCHMARK(BM_FitSupportPlane)->Unit(benchmark::kMillisecond);

}  // namespace
