// The benchmark splits (pipelines/bench/syn-easy.yaml, syn-hard.yaml) and the
// `density` augmenter they use (plugins/datagen/density): the object count
// reaches its range, supports are never removed from under their tops,
// positions spread about the table centre stay on the table, the stage is
// deterministic from the job seed and rejects a table too small for its
// minimum; a few samples of each split hold the right number of objects and
// come from the test demonstrations only.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <set>

#include <nlohmann/json.hpp>

#include "gopla/datagen/dataset.hpp"
#include "gopla/datagen/generation.hpp"
#include "gopla/datagen/sample_io.hpp"
#include "gopla/geometry/layout.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/kernel/plugin_loader.hpp"
#include "gopla/kernel/stage_runner.hpp"

namespace {

namespace fs = std::filesystem;
namespace dg = gopla::datagen;
namespace geo = gopla::geometry;

const gopla::Registry& registry() {
  static const gopla::Registry r = [] {
    gopla::Registry reg;
    gopla::PluginLoader loader(reg);
    for (const char* name : {"density", "demonstrations", "genetic", "assets", "refine_collisions",
                             "orbit_camera", "placement_labels"})
      loader.load_file(fs::path(GOPLA_PLUGIN_DIR) / (std::string(name) + ".so"));
    return reg;
  }();
  return r;
}

geo::Layout demo(const std::string& file) {
  geo::Layout l = geo::read_layout(fs::path(GOPLA_SOURCE_DIR) / "data/demos" / file);
  l.source = file;
  return l;
}

// The density stage alone on `layout`, job seed `seed`.
dg::GeneratedScene densify(const geo::Layout& layout, const std::string& params, std::uint64_t seed) {
  dg::GenerationJob job;
  job.index = seed;
  job.seed = seed;
  dg::GeneratedScene scene;
  scene.layout = layout;
  const gopla::RunInputs inputs{{"job", gopla::Payload::make(job)}, {"scene", gopla::Payload::make(scene)}};
  const auto result = gopla::run_single_stage(
      registry(), "id: density\nkind: augmenter\nplugin: density\nparams: " + params, inputs);
  return result.find("density.scene")->get<dg::GeneratedScene>();
}

// Every `on` names an object of the layout; ids are unique.
void expect_consistent(const geo::Layout& l) {
  std::set<int> ids;
  for (const auto& o : l.objects) EXPECT_TRUE(ids.insert(o.id).second) << "duplicate id " << o.id;
  for (const auto& o : l.objects) {
    if (o.on != 0) {
      EXPECT_TRUE(ids.count(o.on)) << "object " << o.id << " rests on missing " << o.on;
    }
  }
}

// Every footprint box on the table.
void expect_on_table(const geo::Layout& l) {
  for (const auto& o : l.objects) {
    ASSERT_TRUE(o.size.has_value());
    const double c = std::abs(std::cos(o.yaw)), s = std::abs(std::sin(o.yaw));
    const double hx = 0.5 * (c * o.size->x() + s * o.size->y()),
                 hy = 0.5 * (s * o.size->x() + c * o.size->y());
    EXPECT_LE(std::abs(o.position.x()) + hx, 0.5 * l.support_size.x() + 1e-9) << "object " << o.id;
    EXPECT_LE(std::abs(o.position.y()) + hy, 0.5 * l.support_size.y() + 1e-9) << "object " << o.id;
  }
}

TEST(Density, ReachesItsCountRange) {
  const geo::Layout desk = demo("office-desk-left.yaml");  // 9 objects on 1.2 x 0.7 m
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const auto fewer = densify(desk, "{ objects: [4, 6] }", seed);
    EXPECT_GE(fewer.layout.objects.size(), 4u);
    EXPECT_LE(fewer.layout.objects.size(), 6u);
    const auto more = densify(desk, "{ objects: [12, 14] }", seed);
    EXPECT_GE(more.layout.objects.size(), 12u);
    EXPECT_LE(more.layout.objects.size(), 14u);
    expect_consistent(more.layout);
    expect_on_table(more.layout);
    ASSERT_EQ(more.history.size(), 1u);
    EXPECT_EQ(more.history[0]["plugin"], "density");
    EXPECT_EQ(more.history[0]["added"].size(), more.layout.objects.size() - desk.objects.size());
    // Added objects are of the scene's categories, with new ids.
    std::set<std::string> categories;
    for (const auto& o : desk.objects) categories.insert(o.category);
    for (const auto& a : more.history[0]["added"]) {
      EXPECT_TRUE(categories.count(a["category"].get<std::string>())) << a.dump();
      EXPECT_GT(a["id"].get<int>(), 10);
    }
  }
}

TEST(Density, NeverRemovesASupport) {
  // The nightstand's glasses case rests on the book: down to two objects, the book stays while the case does.
  const geo::Layout night = demo("nightstand.yaml");
  int case_kept = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const geo::Layout l = densify(night, "{ objects: [2, 2] }", seed).layout;
    ASSERT_EQ(l.objects.size(), 2u);
    expect_consistent(l);
    for (const auto& o : l.objects) case_kept += o.id == 5;
  }
  EXPECT_GT(case_kept, 0);  // the top itself may stay (with its book), not only be removed first
}

TEST(Density, SpreadsAboutTheTableCentreAndStaysOnTheTable) {
  const geo::Layout night = demo("nightstand.yaml");
  const geo::Layout packed = densify(night, "{ objects: [6, 6], spread: [0.5, 0.5] }", 3).layout;
  ASSERT_EQ(packed.objects.size(), night.objects.size());
  for (std::size_t k = 0; k < night.objects.size(); ++k) {
    const auto& o = night.objects[k];
    // A top moves with its base (the book, id 4).
    const Eigen::Vector2d base = o.on == 0 ? o.position : night.objects[2].position;
    EXPECT_NEAR((packed.objects[k].position - o.position - (-0.5) * base).norm(), 0, 1e-12) << o.id;
  }
  const geo::Layout spread = densify(night, "{ objects: [6, 6], spread: [3, 3] }", 3).layout;
  expect_on_table(spread);
  EXPECT_GT(densify(night, "{ objects: [6, 6], spread: [3, 3] }", 3).history[0]["clamped"].get<int>(), 0);
  // The glasses case still over its book.
  EXPECT_NEAR((spread.objects[3].position - spread.objects[2].position -
               (night.objects[3].position - night.objects[2].position))
                  .norm(),
              0, 1e-12);
}

TEST(Density, IsDeterministicFromTheJobSeed) {
  const geo::Layout dining = demo("dining-for-two.yaml");
  const std::string params = "{ objects: [8, 14], spread: [0.7, 1.2] }";
  const auto a = densify(dining, params, 11), b = densify(dining, params, 11),
             c = densify(dining, params, 12);
  EXPECT_EQ(geo::layout_to_yaml(a.layout), geo::layout_to_yaml(b.layout));
  EXPECT_EQ(a.history.dump(), b.history.dump());
  EXPECT_NE(geo::layout_to_yaml(a.layout), geo::layout_to_yaml(c.layout));
}

TEST(Density, RejectsATableTooSmallForItsMinimum) {
  geo::Layout tiny;
  tiny.support_size = {0.25, 0.2};
  geo::LayoutObject mug;
  mug.id = 2;
  mug.category = "mug";
  mug.size = Eigen::Vector3d(0.11, 0.08, 0.1);
  tiny.objects.push_back(mug);
  try {
    (void)densify(tiny, "{ objects: [8, 8], tries: 50 }", 1);
    FAIL() << "eight mugs fitted on a 0.25 x 0.2 m table";
  } catch (const gopla::InfeasibleError& e) {
    EXPECT_EQ(e.reason(), "too_few_objects");
    EXPECT_NE(std::string(e.what()).find("objects min 8"), std::string::npos) << e.what();
  }
}

TEST(Density, BadParametersNameTheStageAndParameter) {
  const geo::Layout night = demo("nightstand.yaml");
  for (const auto& [params, name] :
       std::vector<std::pair<std::string, std::string>>{{"{ objects: [6, 3] }", "'objects'"},
                                                        {"{ spread: [1.2, 0.8] }", "'spread'"},
                                                        {"{ categories: [unicorn] }", "unicorn"}}) {
    try {
      (void)densify(night, params, 1);
      ADD_FAILURE() << params << " accepted";
    } catch (const gopla::InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(name), std::string::npos) << what;
      EXPECT_NE(what.find("density"), std::string::npos) << what;
    }
  }
}

TEST(Density, NearKeepsAddedObjectsByTheOthers) {
  const geo::Layout bar = demo("bar-counter.yaml");  // 11 objects along a 1.8 m counter
  auto aabb = [](const geo::LayoutObject& o) {
    const double c = std::abs(std::cos(o.yaw)), s = std::abs(std::sin(o.yaw));
    return Eigen::Vector2d(0.5 * (c * o.size->x() + s * o.size->y()),
                           0.5 * (s * o.size->x() + c * o.size->y()));
  };
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const geo::Layout l = densify(bar, "{ objects: [14, 14], near: 0.03, clearance: 0.0 }", seed).layout;
    ASSERT_EQ(l.objects.size(), 14u);
    for (std::size_t k = bar.objects.size(); k < l.objects.size(); ++k) {
      const auto& added = l.objects[k];
      bool by_one = false;
      for (const auto& o : bar.objects) {
        const Eigen::Vector2d reach = aabb(o) + aabb(added) + Eigen::Vector2d::Constant(0.03 + 1e-9);
        const Eigen::Vector2d d = (added.position - o.position).cwiseAbs();
        by_one = by_one || (d.x() <= reach.x() && d.y() <= reach.y());
      }
      EXPECT_TRUE(by_one) << "added object " << added.id << " at " << added.position.transpose();
    }
  }
}

// 4 samples of each split, generated in process.
class BenchSplit : public testing::TestWithParam<std::tuple<std::string, int, int>> {};

TEST_P(BenchSplit, HoldsItsObjectCountAndOnlyTestDemonstrations) {
  const auto& [name, lo, hi] = GetParam();
  const fs::path out =
      fs::temp_directory_path() / ("gopla-bench-split-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(out);
  dg::DatasetOptions o;
  o.pipeline = fs::path(GOPLA_SOURCE_DIR) / "pipelines/bench" / (name + ".yaml");
  o.out = out;
  o.samples = 4;
  o.seed = 1;
  dg::generate_dataset(registry(), o);
  const nlohmann::json index = dg::read_dataset_index(out);
  EXPECT_EQ(index["entries"].size(), 4u) << index["failed"].dump();
  const std::set<std::string> test_demos{"office-desk-left.yaml", "dining-for-two.yaml", "nightstand.yaml",
                                         "bar-counter.yaml"};
  for (const auto& e : index["entries"]) {
    EXPECT_GE(e["objects"].get<int>(), lo) << e.dump();
    EXPECT_LE(e["objects"].get<int>(), hi) << e.dump();
    EXPECT_TRUE(test_demos.count(e["source"].get<std::string>())) << e.dump();
    const nlohmann::json s = dg::read_sample_json(out / e["dir"].get<std::string>());
    EXPECT_EQ(s["subsets"].size(), 1u);
    EXPECT_EQ(s["instructions"].size(), 1u) << s["instructions"].dump();
    bool density = false;
    for (const auto& h : s["history"]) {
      if (h["plugin"] == "demonstrations") {
        for (const auto& d : h["donors"]) EXPECT_TRUE(test_demos.count(d.get<std::string>())) << d;
      }
      density = density || h["plugin"] == "density";
    }
    EXPECT_TRUE(density) << s["history"].dump();
  }
  fs::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(Splits, BenchSplit,
                         testing::Values(std::make_tuple("syn-easy", 5, 8),
                                         std::make_tuple("syn-hard", 8, 12)),
                         [](const auto& info) {
                           std::string n = std::get<0>(info.param);
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

}  // namespace
