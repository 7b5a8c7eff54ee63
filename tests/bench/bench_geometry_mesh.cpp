// Meshes and rendering: BM_Render (640x480 RGB-D + instance ids of 12
// procedural objects on a table, instanced; target 15 ms), BM_SampleSurface
// (512 points from an 8k-vertex mesh), BM_BuildScene (the instanced scene of
// 12 objects), BM_BuildAssets (their 12 BVHs, once per asset set),
// BM_RenderScans (the table with YCB scans), BM_ProceduralMesh (12 meshes).
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>

#include "gopla/geometry/mesh_io.hpp"
#include "gopla/geometry/mesh_sampling.hpp"
#include "gopla/geometry/procedural.hpp"
#include "gopla/geometry/render.hpp"

namespace {

using namespace gopla;
using namespace gopla::geometry;

const char* kObjects[12] = {"mug",   "bowl",  "laptop", "bottle", "book",       "keyboard",
                            "mouse", "phone", "plate",  "can",    "cereal box", "plant pot"};

CameraIntrinsics kinect() {
  CameraIntrinsics c;
  c.fx = c.fy = 525.0;
  c.cx = 319.5;
  c.cy = 239.5;
  c.width = 640;
  c.height = 480;
  return c;
}

// A camera 0.75 m above the table, 0.6 m back, looking down 45 degrees at its centre.
Eigen::Isometry3d table_camera() {
  const double tilt = M_PI / 4;
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d(1, 0, 0);
  R.col(2) = Eigen::Vector3d(0, std::cos(tilt), -std::sin(tilt));
  R.col(1) = R.col(2).cross(R.col(0));
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = Eigen::Vector3d(0, -0.6, 0.75);
  return T;
}

struct TableScene {
  std::vector<Mesh> meshes;
  std::vector<Eigen::Isometry3d> poses;
  TableScene() {
    for (int i = 0; i < 12; ++i) {
      meshes.push_back(make_procedural_mesh(kObjects[i], static_cast<std::uint64_t>(i)));
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.linear() = Eigen::AngleAxisd(0.5 * i, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      T.translation() = Eigen::Vector3d(-0.45 + 0.3 * (i % 4), -0.25 + 0.25 * (i / 4), 0.0);
      poses.push_back(T);
    }
  }
};

void populate(Renderer& renderer, const std::vector<int>& assets, const TableScene& scene, int table) {
  renderer.clear_instances();
  renderer.add_instance(table, Eigen::Isometry3d::Identity(), 1, "table");
  for (int i = 0; i < 12; ++i) {
    renderer.add_instance(assets[static_cast<std::size_t>(i)], scene.poses[static_cast<std::size_t>(i)],
                          static_cast<std::uint16_t>(i + 2), kObjects[i]);
  }
}

Mesh table_top() {
  Mesh table = make_box_mesh(Eigen::Vector3f(1.6f, 1.0f, 0.04f));
  table.vertices.row(2).array() -= 0.02f;  // top face at z = 0
  table.rgb = Rgb(150, 110, 70);
  return table;
}

void BM_Render(benchmark::State& state) {
  const TableScene scene;
  Renderer renderer;
  std::vector<int> assets;
  for (const Mesh& m : scene.meshes) assets.push_back(renderer.add_asset(m));
  const int table = renderer.add_asset(table_top());
  populate(renderer, assets, scene, table);
  renderer.commit();
  RenderOptions options;
  options.threads = static_cast<int>(state.range(0));
  long hits = 0;
  Frame frame;  // reused: a data-generation loop renders into the same buffers
  for (auto _ : state) {
    renderer.render_into(frame, kinect(), table_camera(), options);
    hits = 0;
    for (const std::uint16_t id : frame.instances.data) hits += id > 1 ? 1 : 0;
    benchmark::DoNotOptimize(frame.depth.data.data());
  }
  state.counters["object_pixels"] = static_cast<double>(hits);
  state.counters["threads"] = static_cast<double>(options.threads);
}
BENCHMARK(BM_Render)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// The same table with the YCB scans (8k-16k triangles each, 12 instances of
// the 10 scans, 150k triangles in all) where the shared data is present.
void BM_RenderScans(benchmark::State& state) {
  const std::filesystem::path root = std::filesystem::path(GOPLA_SHARED_DATA) / "meshes" / "ycb";
  if (!std::filesystem::is_directory(root)) {
    state.SkipWithError("shared data absent (meshes/ycb)");
    return;
  }
  const TableScene scene;
  Renderer renderer;
  std::vector<int> assets;
  long triangles = 0;
  const char* scans[10] = {"mug",   "bowl",   "plate_circle", "fork",   "knife",
                           "spoon", "teacup", "dish_soup",    "orange", "pear"};
  std::vector<int> scan_assets;
  for (const char* name : scans) {
    const Mesh mesh = rest_on_ground(load_mesh(root / name / "mesh.obj", [](const std::string&) {}));
    scan_assets.push_back(renderer.add_asset(mesh));
    triangles += mesh.faces.cols();
  }
  for (int i = 0; i < 12; ++i) assets.push_back(scan_assets[static_cast<std::size_t>(i % 10)]);
  const int table = renderer.add_asset(table_top());
  populate(renderer, assets, scene, table);
  RenderOptions options;
  options.threads = static_cast<int>(state.range(0));
  Frame frame;
  for (auto _ : state) {
    renderer.render_into(frame, kinect(), table_camera(), options);
    benchmark::DoNotOptimize(frame.depth.data.data());
  }
  state.counters["asset_triangles"] = static_cast<double>(triangles);
}
BENCHMARK(BM_RenderScans)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_SampleSurface(benchmark::State& state) {
  const Mesh sphere = make_sphere_mesh(0.05f, 128);  // 8 064 vertices, 16 128 triangles
  std::uint64_t seed = 0;
  for (auto _ : state) {
    SurfaceSamples samples = sample_surface(sphere, 512, ++seed);
    benchmark::DoNotOptimize(samples.points.data());
  }
  state.counters["vertices"] = static_cast<double>(sphere.vertices.cols());
}
BENCHMARK(BM_SampleSurface)->Unit(benchmark::kMicrosecond);

void BM_BuildScene(benchmark::State& state) {
  const TableScene scene;
  Renderer renderer;
  std::vector<int> assets;
  for (const Mesh& m : scene.meshes) assets.push_back(renderer.add_asset(m));
  const int table = renderer.add_asset(table_top());
  for (auto _ : state) {
    populate(renderer, assets, scene, table);
    renderer.commit();
  }
  state.counters["instances"] = static_cast<double>(renderer.instance_count());
}
BENCHMARK(BM_BuildScene)->Unit(benchmark::kMicrosecond);

void BM_BuildAssets(benchmark::State& state) {
  const TableScene scene;
  const BvhBuild build = state.range(0) == 0 ? BvhBuild::Fast : BvhBuild::Quality;
  long triangles = 0;
  for (const Mesh& m : scene.meshes) triangles += m.faces.cols();
  Renderer renderer;
  for (auto _ : state) {
    renderer.clear_assets();
    for (const Mesh& m : scene.meshes) benchmark::DoNotOptimize(renderer.add_asset(m, build));
  }
  state.counters["triangles"] = static_cast<double>(triangles);
  state.SetLabel(build == BvhBuild::Fast ? "fast" : "quality");
}
BENCHMARK(BM_BuildAssets)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_ProceduralMesh(benchmark::State& state) {
  std::uint64_t seed = 0;
  for (auto _ : state) {
    for (const char* name : kObjects)
      benchmark::DoNotOptimize(make_procedural_mesh(name, ++seed).faces.data());
  }
}
BENCHMARK(BM_ProceduralMesh)->Unit(benchmark::kMillisecond);

}  // namespace
