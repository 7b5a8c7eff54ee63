// generate_dataset over the bundled data pipelines.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>

#include <Eigen/Geometry>

#include <nlohmann/json.hpp>

#include "dataset_support.hpp"
#include "gopla/datagen/labels.hpp"
#include "gopla/datagen/mutation.hpp"
#include "gopla/datagen/sample_io.hpp"
#include "gopla/geometry/collision.hpp"
#include "gopla/geometry/layout.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/types/relation.hpp"

namespace {

using namespace gopla_testing;
namespace dg = gopla::datagen;

std::vector<fs::path> sample_dirs(const fs::path& out) {
  std::vector<fs::path> dirs;
  for (const auto& e : fs::directory_iterator(out / "samples"))
    if (e.is_directory()) dirs.push_back(e.path());
  std::sort(dirs.begin(), dirs.end());
  return dirs;
}

TEST(Generate, WritesEverySampleWithItsFiles) {
  const fs::path& out = reference_dataset();
  const nlohmann::json index = dg::read_dataset_index(out);
  ASSERT_EQ(index["entries"].size() + index["failed"].size(), 6u);
  EXPECT_EQ(index["entries"].size(), 6u) << index["failed"].dump();
  for (const fs::path& dir : sample_dirs(out)) {
    for (const char* file : {"rgb.png", "depth.png", "instances.png", "camera.yaml", "objects.yaml",
                             "layout.yaml", "sample.json", "points.pcd", "object.pcd"})
      EXPECT_TRUE(fs::exists(dir / file)) << dir / file;
    const nlohmann::json s = dg::read_sample_json(dir);
    EXPECT_GE(s["plans"].size(), 1u);
    EXPECT_EQ(s["arrays"]["scene_points"], 2048);
    EXPECT_EQ(s["arrays"]["object_points"], 512);
    EXPECT_FALSE(s["instructions"].empty());
    EXPECT_EQ(s["pipeline"], "datagen-gopla");
    ASSERT_EQ(s["history"].size(), 6u)
        << s["history"].dump();  // source, augment, assets, refine, camera, label
    EXPECT_TRUE(s.contains("refinement"));
  }
  EXPECT_FALSE(fs::exists(out / "samples" / ".partial-000000"));
}

TEST(Generate, IsByteIdenticalWhateverTheJobs) {
  const fs::path out = scratch_dir("jobs2");
  dg::DatasetOptions o = small_run("gopla.yaml", out, 6);
  o.jobs = 2;
  dg::generate_dataset(datagen_registry(), o);
  const auto a = tree_contents(reference_dataset());
  const auto b = tree_contents(out);
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [name, bytes] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    EXPECT_TRUE(b.at(name) == bytes) << name << " differs";
  }
}

TEST(Generate, ShardsMergeIntoTheSameDataSet) {
  const fs::path out = scratch_dir("shards");
  for (std::uint64_t i = 0; i < 3; ++i) {
    dg::DatasetOptions o = small_run("gopla.yaml", out, 6);
    o.shard = {i, 3};
    const dg::DatasetReport r = dg::generate_dataset(datagen_registry(), o);
    EXPECT_EQ(r.total, 2u);
    EXPECT_EQ(r.index.filename(), "index.shard-" + std::to_string(i) + "-of-3.json");
  }
  EXPECT_FALSE(fs::exists(out / "index.json"));
  dg::merge_shard_indexes(out);
  auto a = tree_contents(reference_dataset());
  auto b = tree_contents(out);
  for (std::uint64_t i = 0; i < 3; ++i) b.erase("index.shard-" + std::to_string(i) + "-of-3.json");
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [name, bytes] : a) EXPECT_TRUE(b.count(name) && b.at(name) == bytes) << name;
}

TEST(Generate, MergeNamesTheMissingShard) {
  const fs::path out = scratch_dir("missing-shard");
  dg::DatasetOptions o = small_run("gopla.yaml", out, 4);
  o.shard = {1, 2};
  dg::generate_dataset(datagen_registry(), o);
  try {
    dg::merge_shard_indexes(out);
    FAIL() << "merged with a shard missing";
  } catch (const gopla::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing for shards 0 of 2"), std::string::npos) << e.what();
  }
}

TEST(Generate, ResumesAndRemovesPartialSamples) {
  const fs::path out = scratch_dir("resume");
  dg::generate_dataset(datagen_registry(), small_run("gopla.yaml", out, 3));
  // As a killed run leaves it: a half-written sample, and sample 2 not there at all.
  fs::remove_all(out / "samples" / "000002");
  fs::create_directories(out / "samples" / ".partial-000002");
  std::ofstream(out / "samples" / ".partial-000002" / "rgb.png") << "half";
  const dg::DatasetReport r = dg::generate_dataset(datagen_registry(), small_run("gopla.yaml", out, 6));
  EXPECT_EQ(r.skipped, 2u);
  EXPECT_EQ(r.written, 4u);
  const auto a = tree_contents(reference_dataset());
  const auto b = tree_contents(out);
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [name, bytes] : a) EXPECT_TRUE(b.count(name) && b.at(name) == bytes) << name;
}

TEST(Generate, RefusesAnotherDataSetInTheSameFolder) {
  const fs::path out = scratch_dir("foreign");
  dg::generate_dataset(datagen_registry(), small_run("gopla.yaml", out, 1));
  dg::DatasetOptions o = small_run("gopla.yaml", out, 1);
  o.seed = 8;
  try {
    dg::generate_dataset(datagen_registry(), o);
    FAIL() << "mixed two seeds in one folder";
  } catch (const gopla::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("seed 7"), std::string::npos) << e.what();
  }
}

// Issue 21, B14: a rerun asking for fewer samples would index a part of the
// folder while dataset.json and the folders say the whole.
TEST(Generate, RefusesFewerSamplesThanTheFolderHolds) {
  const fs::path out = scratch_dir("fewer");
  dg::generate_dataset(datagen_registry(), small_run("gopla.yaml", out, 2));
  try {
    dg::generate_dataset(datagen_registry(), small_run("gopla.yaml", out, 1));
    FAIL() << "indexed 1 of 2 samples";
  } catch (const gopla::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("holds a data set of 2 samples (dataset.json); --samples 1 would "
                                         "index only part of it"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(dg::read_dataset_index(out)["entries"].size(), 2u) << "the index is untouched";
}

TEST(Generate, RefusesAFileAsTheOutputFolder) {
  const fs::path out = scratch_dir("onto-a-file") / "data.json";
  std::ofstream(out) << "mine";
  try {
    dg::generate_dataset(datagen_registry(), small_run("gopla.yaml", out, 1));
    FAIL() << "wrote into a file";
  } catch (const gopla::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("data.json: is a file, expected a data set folder"),
              std::string::npos)
        << e.what();
  }
  std::ifstream in(out);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "mine");
}

// Every generated scene, checked by FCL directly (not through the refiner's
// own check): no two objects touch, except an object and the one it rests on;
// every footprint lies on the table.
TEST(Generate, ScenesAreCollisionFreeByAnIndependentCheck) {
  for (const fs::path& dir : sample_dirs(reference_dataset())) {
    const gopla::geometry::Layout layout = gopla::geometry::read_layout(dir / "layout.yaml");
    const dg::LayoutPoses poses = dg::layout_poses(layout, 16);
    for (std::size_t i = 0; i < layout.objects.size(); ++i) {
      const auto& a = layout.objects[i];
      gopla::geometry::CollisionWorld world;
      for (std::size_t j = 0; j < layout.objects.size(); ++j) {
        const auto& b = layout.objects[j];
        if (j == i || a.on == b.id || b.on == a.id) continue;
        world.add_mesh(poses.models[j].mesh, poses.T_world_object[j], b.id);
      }
      if (world.mesh_count() == 0) continue;
      const gopla::geometry::CollisionMesh mesh(poses.models[i].mesh);
      EXPECT_FALSE(world.collides(mesh, {poses.T_world_object[i]}).front())
          << dir << ": object " << a.id << " (" << a.category << ") collides";
      const Eigen::Matrix3Xd v = poses.T_world_object[i] * poses.models[i].mesh.vertices.cast<double>();
      EXPECT_LE(v.row(0).cwiseAbs().maxCoeff(), layout.support_size.x() / 2 + 0.002)
          << dir << " object " << a.id;
      EXPECT_LE(v.row(1).cwiseAbs().maxCoeff(), layout.support_size.y() / 2 + 0.002)
          << dir << " object " << a.id;
    }
  }
}

// Each plan of sample.json, re-measured from layout.yaml: the direction from
// the anchor's footprint centre to the object's, in the camera's heading
// frame, lies in the relation's 45-degree sector; `on` is the object's base.
TEST(Generate, PlansAgreeWithTheGeometry) {
  int checked = 0;
  for (const fs::path& dir : sample_dirs(reference_dataset())) {
    const nlohmann::json s = dg::read_sample_json(dir);
    const gopla::geometry::Layout layout = gopla::geometry::read_layout(dir / "layout.yaml");
    const dg::LayoutPoses poses = dg::layout_poses(layout, 16);
    const Eigen::Vector3d view = layout.camera.target - layout.camera.eye;
    const double heading = std::atan2(view.y(), view.x()) - M_PI / 2;
    auto centre = [&](int id) {
      for (std::size_t k = 0; k < layout.objects.size(); ++k)
        if (layout.objects[k].id == id) {
          const Eigen::Matrix3Xd v = poses.T_world_object[k] * poses.models[k].mesh.vertices.cast<double>();
          const Eigen::Vector2d lo = v.topRows<2>().rowwise().minCoeff(),
                                hi = v.topRows<2>().rowwise().maxCoeff();
          return Eigen::Vector2d(Eigen::Rotation2Dd(-heading) * (0.5 * (lo + hi)));
        }
      ADD_FAILURE() << "no object " << id;
      return Eigen::Vector2d(0, 0);
    };
    const int object = s["object"]["id"];
    const gopla::geometry::LayoutObject* placed = nullptr;
    for (const auto& o : layout.objects)
      if (o.id == object) placed = &o;
    ASSERT_NE(placed, nullptr) << dir;
    for (const auto& plan : s["plans"]) {
      const int anchor = plan["anchor_id"];
      const std::string relation = plan["relation"];
      if (relation == "on") {
        EXPECT_EQ(placed->on, anchor) << dir;
        continue;
      }
      const Eigen::Vector2d d = centre(object) - centre(anchor);
      const gopla::Relation r = gopla::relation_for_angle(std::atan2(d.y(), d.x()));
      // Footprint hulls and bounding-box centres differ slightly: allow the neighbouring sector at the edge.
      const double want = *gopla::relation_angle(*gopla::parse_relation(relation));
      double off = std::remainder(std::atan2(d.y(), d.x()) - want, 2 * M_PI);
      EXPECT_LE(std::abs(off), M_PI / 8 + 0.1)
          << dir << ": " << relation << " of anchor " << anchor << ", measured " << gopla::to_string(r);
      ++checked;
    }
  }
  EXPECT_GT(checked, 3);
}

TEST(Generate, NoAugmentationKeepsTheDemonstrations) {
  const fs::path out = scratch_dir("d1");
  dg::generate_dataset(datagen_registry(), small_run("no_augmentation.yaml", out, 3));
  for (const fs::path& dir : sample_dirs(out)) {
    const nlohmann::json s = dg::read_sample_json(dir);
    EXPECT_EQ(s["pipeline"], "datagen-no-augmentation");
    for (const auto& h : s["history"]) EXPECT_NE(h["plugin"], "genetic");
    const auto demo = gopla::geometry::read_layout(fs::path(GOPLA_SOURCE_DIR) / "data/demos" /
                                                   s["source"].get<std::string>());
    const auto layout = gopla::geometry::read_layout(dir / "layout.yaml");
    std::multiset<std::string> a, b;
    for (const auto& o : demo.objects) a.insert(o.category);
    for (const auto& o : layout.objects) b.insert(o.category);
    EXPECT_TRUE(std::includes(a.begin(), a.end(), b.begin(), b.end()))
        << dir << ": categories not the demo's";
  }
}

TEST(Generate, RandomClutterHasNoDemonstration) {
  const fs::path out = scratch_dir("d2");
  dg::generate_dataset(datagen_registry(), small_run("random_clutter.yaml", out, 3));
  const nlohmann::json index = dg::read_dataset_index(out);
  EXPECT_EQ(index["entries"].size(), 3u) << index["failed"].dump();
  for (const fs::path& dir : sample_dirs(out))
    EXPECT_EQ(dg::read_sample_json(dir)["source"], "random_clutter");
}

// `stack`: objects rest on top of boxes, books and cases, centre over the
// base's top, clear of the other objects, one level deep; without it nothing
// is stacked.
TEST(Generate, RandomClutterStacksOnBoxShapedBases) {
  const std::set<std::string> bases{"book",    "box",        "cereal box", "dvd box",
                                    "cd case", "tissue box", "notebook"};
  auto layouts_of = [](const fs::path& out) {
    std::vector<gopla::geometry::Layout> layouts;
    for (const fs::path& dir : sample_dirs(out))
      layouts.push_back(gopla::geometry::read_layout(dir / "layout.yaml"));
    return layouts;
  };
  const fs::path plain = scratch_dir("d2-plain");
  dg::DatasetOptions without = small_run("recogniser.yaml", plain, 4);
  without.overrides = {{"source.stack=0", 1}};
  dg::generate_dataset(datagen_registry(), without);
  for (const auto& layout : layouts_of(plain))
    for (const auto& o : layout.objects) EXPECT_EQ(o.on, 0) << o.id;

  const fs::path piled = scratch_dir("d2-stack");
  dg::DatasetOptions options = small_run("recogniser.yaml", piled, 4);
  options.overrides = {{"source.stack=1", 1}};
  dg::generate_dataset(datagen_registry(), options);
  int stacked = 0;
  for (const auto& layout : layouts_of(piled)) {
    for (const auto& o : layout.objects) {
      if (o.on == 0) continue;
      ++stacked;
      const auto base = std::find_if(layout.objects.begin(), layout.objects.end(),
                                     [&](const auto& b) { return b.id == o.on; });
      ASSERT_NE(base, layout.objects.end()) << o.id;
      EXPECT_EQ(base->on, 0) << "one level only";
      EXPECT_TRUE(bases.count(base->category)) << base->category;
      ASSERT_TRUE(base->size);
      const Eigen::Vector2d local = Eigen::Rotation2Dd(-base->yaw) * (o.position - base->position);
      EXPECT_LE(std::abs(local.x()), 0.5 * base->size->x()) << o.id << " is not over its base";
      EXPECT_LE(std::abs(local.y()), 0.5 * base->size->y()) << o.id << " is not over its base";
    }
  }
  EXPECT_GE(stacked, 2);
}

// `sizes: log_uniform`: each side is uniform on a log scale between the
// category's bounds (its position log(s/min)/log(max/min) averages 1/2),
// where the uniform draw sits higher on that scale (about 2/3 for a box).
TEST(Generate, RandomClutterDrawsSizesOnALogScaleWhenAsked) {
  const gopla::geometry::CategoryTable table =
      gopla::geometry::CategoryTable::load(gopla::geometry::CategoryTable::default_file());
  auto log_positions = [&](const std::string& sizes, const std::string& name) {
    const fs::path out = scratch_dir(name);
    dg::DatasetOptions options = small_run("recogniser.yaml", out, 4);
    // Boxes only: their sides span factors of 6 to 10, where the two draws differ most.
    options.overrides = {{"source.lying=0", 1}, {"source.categories=[box]", 1}, {"source.sizes=" + sizes, 1}};
    dg::generate_dataset(datagen_registry(), options);
    std::vector<double> positions;
    for (const fs::path& dir : sample_dirs(out))
      for (const auto& o : gopla::geometry::read_layout(dir / "layout.yaml").objects) {
        if (!o.size) continue;
        const gopla::geometry::SizeRange range = dg::mutation_size_range(table, o.category);
        for (int a = 0; a < 3; ++a) {
          const double p = std::log((*o.size)[a] / range.min[a]) / std::log(range.max[a] / range.min[a]);
          EXPECT_GE(p, -1e-6) << o.category;
          EXPECT_LE(p, 1 + 1e-6) << o.category;
          positions.push_back(p);
        }
      }
    return positions;
  };
  auto mean = [](const std::vector<double>& v) {
    double s = 0;
    for (const double x : v) s += x;
    return v.empty() ? 0.0 : s / static_cast<double>(v.size());
  };
  const std::vector<double> logged = log_positions("log_uniform", "d2-log-sizes");
  const std::vector<double> uniform = log_positions("uniform", "d2-uniform-sizes");
  ASSERT_GE(logged.size(), 60u);
  ASSERT_GE(uniform.size(), 60u);
  EXPECT_NEAR(mean(logged), 0.5, 0.08);
  EXPECT_GT(mean(uniform), mean(logged) + 0.1);
}

TEST(Generate, BadDemonstrationIndexNamesTheFile) {
  const fs::path out = scratch_dir("bad-index");
  dg::DatasetOptions o = small_run("gopla.yaml", out, 1);
  o.overrides = {{"source.index=/nonexistent/index.yaml", 1}};
  try {
    dg::generate_dataset(datagen_registry(), o);
    FAIL() << "ran without demonstrations";
  } catch (const gopla::Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/index.yaml"), std::string::npos) << e.what();
  }
}

TEST(Generate, UnknownPluginIsAValidationError) {
  const fs::path dir = scratch_dir("bad-pipeline");
  std::ofstream(dir / "p.yaml")
      << "gopla: 1\nname: x\nstages:\n  - { id: source, kind: layout_source, plugin: nope }\n";
  dg::DatasetOptions o = small_run("gopla.yaml", dir / "out", 1);
  o.pipeline = dir / "p.yaml";
  EXPECT_THROW(dg::generate_dataset(datagen_registry(), o), gopla::ValidationError);
}

}  // namespace
