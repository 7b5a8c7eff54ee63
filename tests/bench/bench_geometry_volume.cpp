// TSDF volumes and collision checks: integration of one 640x480 frame into
// 128^3 voxels, batched pose costs (80 poses x 512 points, value + gradient),
// FCL collision of 80 poses against 12 scene objects, and the cloud test.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "../geometry/volume/volume_test_meshes.hpp"
#include "gopla/geometry/collision.hpp"
#include "gopla/geometry/tsdf.hpp"

namespace {

using namespace gopla;
using namespace gopla::geometry;

// A Kinect-like frame of a table plane seen from 45 degrees above, with six
// box-shaped objects raised 10 cm towards the camera.
Frame table_frame() {
  Frame frame;
  frame.camera.fx = frame.camera.fy = 525.0;
  frame.camera.cx = 319.5;
  frame.camera.cy = 239.5;
  frame.camera.width = 640;
  frame.camera.height = 480;
  frame.depth = DepthImage(640, 480);
  const Eigen::Vector3d n = Eigen::Vector3d(0, -1, 1).normalized();
  const double d = n.dot(Eigen::Vector3d(0, 0, 1.0));
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      const Eigen::Vector3d ray((u - 319.5) / 525.0, (v - 239.5) / 525.0, 1);
      double z = d / n.dot(ray);
      if ((u / 80) % 2 == 1 && (v / 120) % 2 == 1) z -= 0.1;
      frame.depth.at(u, v) = static_cast<std::uint16_t>(std::lround(z * 1000));
    }
  }
  return frame;
}

void BM_TsdfIntegrate(benchmark::State& state) {
  const Frame frame = table_frame();
  TsdfGrid grid;
  grid.voxel_size = 0.01f;
  grid.truncation = 0.04f;
  grid.dims = {128, 128, 128};
  grid.origin << -0.64f, -0.64f, 0.5f;  // camera frame: 1.28 m cube from 0.5 m to 1.78 m
  IntegrateOptions options;
  options.threads = static_cast<int>(state.range(0));
  TsdfVolume volume(grid);
  for (auto _ : state) {
    volume.integrate(frame, Eigen::Isometry3d::Identity(), options);
    benchmark::DoNotOptimize(volume.values().data());
  }
  state.counters["voxels"] = static_cast<double>(grid.voxel_count());
}
BENCHMARK(BM_TsdfIntegrate)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMillisecond)->UseRealTime();

// Twelve closed objects on a 1 x 0.8 m table (support frame, z up), a few
// hundred to a few thousand triangles each.
struct TableScene {
  std::vector<Mesh> meshes;
  std::vector<Eigen::Isometry3d> poses;
};

TableScene table_scene() {
  TableScene scene;
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> size(0.03f, 0.08f);
  for (int n = 0; n < 12; ++n) {
    const Eigen::Vector3f half(size(rng), size(rng), size(rng));
    Mesh mesh = n % 3 == 2 ? test::box_mesh(half) : test::icosphere_mesh(1.0f, n % 3 == 0 ? 3 : 4);
    if (n % 3 != 2) mesh.vertices = half.asDiagonal() * mesh.vertices;  // ellipsoid
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::AngleAxisd(0.4 * n, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    pose.translation() << -0.375 + 0.25 * (n % 4), -0.25 + 0.25 * (n / 4), half.z();
    scene.meshes.push_back(std::move(mesh));
    scene.poses.push_back(pose);
  }
  return scene;
}

Mesh object_mesh() {
  Mesh mesh = test::icosphere_mesh(1.0f, 3);
  mesh.vertices = Eigen::Vector3f(0.05f, 0.03f, 0.04f).asDiagonal() * mesh.vertices;
  mesh.vertices.row(2).array() += 0.04f;  // resting on z = 0
  return mesh;
}

PoseBatch random_poses(int count) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> x(-0.5, 0.5), y(-0.4, 0.4), yaw(-M_PI, M_PI);
  PoseBatch poses;
  poses.poses.resize(count, 3);
  for (int p = 0; p < count; ++p) poses.poses.row(p) << x(rng), y(rng), yaw(rng);
  return poses;
}

Eigen::Matrix3Xf object_points(int count) {
  // The object mesh's vertices are near-uniform on its surface; take every k-th.
  const Mesh mesh = object_mesh();
  Eigen::Matrix3Xf points(3, count);
  for (int i = 0; i < count; ++i) points.col(i) = mesh.vertices.col(i % mesh.vertices.cols());
  return points;
}

TsdfVolume table_volume() {
  const TableScene scene = table_scene();
  std::vector<Eigen::Isometry3f> poses;
  for (const auto& pose : scene.poses) poses.push_back(pose.cast<float>());
  const Eigen::AlignedBox3f table(Eigen::Vector3f(-0.5f, -0.4f, -0.02f), Eigen::Vector3f(0.5f, 0.4f, 0.2f));
  return TsdfVolume::from_meshes(TsdfGrid::covering(table, 0.005f, 0.02f), scene.meshes, poses);
}

void BM_TsdfFromMeshes(benchmark::State& state) {
  const TableScene scene = table_scene();
  std::vector<Eigen::Isometry3f> poses;
  for (const auto& pose : scene.poses) poses.push_back(pose.cast<float>());
  const Eigen::AlignedBox3f table(Eigen::Vector3f(-0.5f, -0.4f, -0.02f), Eigen::Vector3f(0.5f, 0.4f, 0.2f));
  const TsdfGrid grid = TsdfGrid::covering(table, 0.005f, 0.02f);
  for (auto _ : state) benchmark::DoNotOptimize(TsdfVolume::from_meshes(grid, scene.meshes, poses));
  state.counters["voxels"] = static_cast<double>(grid.voxel_count());
}
BENCHMARK(BM_TsdfFromMeshes)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same scene from the assets' own volumes (built once, outside the loop),
// resampled at their poses: the data-generation path.
void BM_TsdfFromAssets(benchmark::State& state) {
  const TableScene scene = table_scene();
  std::vector<TsdfVolume> assets;
  for (const Mesh& mesh : scene.meshes) {
    assets.push_back(TsdfVolume::from_meshes(TsdfGrid::covering(mesh.bounds(), 0.005f, 0.02f, 0.025f), {mesh},
                                             {Eigen::Isometry3f::Identity()}));
  }
  const Eigen::AlignedBox3f table(Eigen::Vector3f(-0.5f, -0.4f, -0.02f), Eigen::Vector3f(0.5f, 0.4f, 0.2f));
  const TsdfGrid grid = TsdfGrid::covering(table, 0.005f, 0.02f);
  for (auto _ : state) {
    TsdfVolume volume(grid);
    for (std::size_t n = 0; n < assets.size(); ++n)
      volume.add_volume(assets[n], scene.poses[n].cast<float>());
    benchmark::DoNotOptimize(volume.values().data());
  }
}
BENCHMARK(BM_TsdfFromAssets)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_TsdfQuery(benchmark::State& state) {
  const TsdfVolume volume = table_volume();
  const PoseBatch poses = random_poses(80);
  const Eigen::Matrix3Xf points = object_points(512);
  for (auto _ : state) benchmark::DoNotOptimize(collision_cost(volume, poses, points));
  state.SetItemsProcessed(state.iterations() * 80 * 512);
}
BENCHMARK(BM_TsdfQuery)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_CollisionBatch(benchmark::State& state) {
  const TableScene scene = table_scene();
  CollisionWorld world;
  for (std::size_t n = 0; n < scene.meshes.size(); ++n)
    world.add_mesh(scene.meshes[n], scene.poses[n], int(n) + 1);
  const CollisionMesh object(object_mesh());
  const std::vector<Eigen::Isometry3d> poses =
      placement_poses(random_poses(80), Eigen::Isometry3d::Identity());
  long hits = 0;
  for (auto _ : state) {
    const std::vector<bool> hit = world.collides(object, poses);
    hits = std::count(hit.begin(), hit.end(), true);
    benchmark::DoNotOptimize(hits);
  }
  state.counters["colliding"] = static_cast<double>(hits);
}
BENCHMARK(BM_CollisionBatch)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CollisionDistanceBatch(benchmark::State& state) {
  const TableScene scene = table_scene();
  CollisionWorld world;
  for (std::size_t n = 0; n < scene.meshes.size(); ++n)
    world.add_mesh(scene.meshes[n], scene.poses[n], int(n) + 1);
  const CollisionMesh object(object_mesh());
  const std::vector<Eigen::Isometry3d> poses =
      placement_poses(random_poses(80), Eigen::Isometry3d::Identity());
  for (auto _ : state) benchmark::DoNotOptimize(world.distances(object, poses));
}
BENCHMARK(BM_CollisionDistanceBatch)->Unit(benchmark::kMillisecond)->UseRealTime();

// 80 poses x 512 object points against a 213k-point cloud (a table sampled
// every 2 mm plus the objects' mesh vertices), the table left out at set_cloud.
void BM_CloudCollisionBatch(benchmark::State& state) {
  const TableScene scene = table_scene();
  PointCloud cloud;
  std::vector<Eigen::Vector3f> points;
  std::vector<int> instance;
  for (int j = 0; j < 400; ++j) {
    for (int i = 0; i < 500; ++i) {
      points.emplace_back(-0.5f + 0.002f * i, -0.4f + 0.002f * j, 0.0f);
      instance.push_back(100);
    }
  }
  for (std::size_t n = 0; n < scene.meshes.size(); ++n) {
    const Mesh posed = scene.meshes[n].transformed(scene.poses[n].cast<float>());
    for (Eigen::Index v = 0; v < posed.vertices.cols(); ++v) {
      points.emplace_back(posed.vertices.col(v));
      instance.push_back(static_cast<int>(n) + 1);
    }
  }
  cloud.xyz.resize(3, static_cast<Eigen::Index>(points.size()));
  cloud.instance.resize(static_cast<Eigen::Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) {
    cloud.xyz.col(static_cast<Eigen::Index>(i)) = points[i];
    cloud.instance[static_cast<Eigen::Index>(i)] = instance[i];
  }
  CollisionWorld world;
  world.set_cloud(cloud, {100});
  const Eigen::Matrix3Xf object = object_points(512);
  const std::vector<Eigen::Isometry3d> poses =
      placement_poses(random_poses(80), Eigen::Isometry3d::Identity());
  for (auto _ : state) benchmark::DoNotOptimize(world.cloud_collides(object, poses));
  state.counters["cloud"] = static_cast<double>(points.size());
}
BENCHMARK(BM_CloudCollisionBatch)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
