// Ground-truth labels of generated samples: plans, subsets, affordance labels,
// poses, clouds and instructions (core/datagen/labels.hpp).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>

#include "gopla/datagen/instructions.hpp"
#include "gopla/datagen/labels.hpp"
#include "gopla/datagen/surface_prints.hpp"
#include "gopla/geometry/categories.hpp"
#include "gopla/geometry/footprint.hpp"
#include "gopla/geometry/layout.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/types/affordance_label.hpp"

namespace fs = std::filesystem;
using namespace gopla;
using namespace gopla::datagen;

namespace {

geometry::LayoutObject object(int id, const std::string& category, double x, double y, Eigen::Vector3d size,
                              int on = 0, double yaw = 0.0) {
  geometry::LayoutObject o;
  o.id = id;
  o.category = category;
  o.position = {x, y};
  o.yaw = yaw;
  o.size = size;
  o.on = on;
  o.seed = static_cast<std::uint64_t>(id) * 11;
  return o;
}

geometry::Layout with(std::string name, std::vector<geometry::LayoutObject> objects) {
  geometry::Layout l;
  l.source = std::move(name);
  l.objects = std::move(objects);
  l.support_id = 1;
  return l;
}

// A mug right of a keyboard; a lamp far away on the left.
geometry::Layout mug_keyboard() {
  return with("mug-keyboard", {object(2, "keyboard", 0.0, 0.0, {0.40, 0.14, 0.03}),
                               object(3, "mug", 0.30, 0.0, {0.09, 0.09, 0.10}),
                               object(4, "lamp", -0.45, 0.20, {0.15, 0.15, 0.35})});
}

// A mug on a book, a plate right of the book.
geometry::Layout mug_on_book() {
  return with("mug-on-book", {object(2, "book", 0.0, 0.0, {0.15, 0.22, 0.04}),
                              object(3, "mug", 0.0, 0.0, {0.09, 0.09, 0.10}, 2),
                              object(4, "plate", 0.32, 0.0, {0.24, 0.24, 0.02})});
}

// A fork left of a plate; a glass behind right of the plate, out of the fork's reach.
geometry::Layout fork_plate() {
  return with("fork-plate", {object(2, "plate", 0.0, 0.0, {0.26, 0.26, 0.02}),
                             object(3, "fork", -0.19, 0.0, {0.025, 0.19, 0.015}),
                             object(4, "glass", 0.20, 0.20, {0.08, 0.08, 0.12})});
}

// A glass between a red and a blue mug (mugs 0.20 m left and right of it).
geometry::Layout two_mugs() {
  auto red = object(2, "mug", -0.20, 0.0, {0.09, 0.09, 0.10});
  red.colour = geometry::colour_by_name("red");
  auto blue = object(3, "mug", 0.20, 0.0, {0.09, 0.09, 0.10});
  blue.colour = geometry::colour_by_name("blue");
  return with("two-mugs", {red, blue, object(4, "glass", 0.0, 0.0, {0.08, 0.08, 0.12})});
}

std::vector<std::pair<int, Relation>> pairs(const std::vector<Plan>& plans) {
  std::vector<std::pair<int, Relation>> out;
  for (const Plan& p : plans) out.emplace_back(p.anchor_id, p.relation);
  return out;
}

LabelOptions place(int id) {
  LabelOptions o;
  o.object_id = id;
  return o;
}

const fs::path kDemos = fs::path(GOPLA_SOURCE_DIR) / "data" / "demos";

std::vector<fs::path> demo_files() {
  std::ifstream in(kDemos / "index.yaml");
  const std::regex file_re(R"(file:\s*([A-Za-z0-9_.-]+\.yaml))");
  std::vector<fs::path> out;
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_search(line, m, file_re)) out.push_back(kDemos / m[1].str());
  }
  return out;
}

// The samples of every demo, made once (seed = position in the index).
struct DemoSample {
  geometry::Layout layout;
  Sample sample;
  double seconds = 0;
};
const std::vector<DemoSample>& demo_samples() {
  static const std::vector<DemoSample> all = [] {
    std::vector<DemoSample> out;
    std::uint64_t seed = 0;
    for (const fs::path& f : demo_files()) {
      DemoSample d;
      d.layout = geometry::read_layout(f);
      const auto t0 = std::chrono::steady_clock::now();
      d.sample = make_sample(d.layout, seed++);
      d.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      out.push_back(std::move(d));
    }
    return out;
  }();
  return all;
}

// Checks shared by the hand-made and the demo samples.
void check_relations(const geometry::Layout& layout, const Sample& s, double gap_limit = 0.25) {
  const LayoutPoses poses = layout_poses(layout, 16);
  std::map<int, geometry::Footprint> fp;
  std::map<int, int> on;
  for (std::size_t i = 0; i < layout.objects.size(); ++i) {
    const Eigen::Matrix3Xd v = poses.T_world_object[i] * poses.models[i].mesh.vertices.cast<double>();
    fp[layout.objects[i].id] = geometry::footprint_of(v);
    on[layout.objects[i].id] = layout.objects[i].on;
  }
  for (const Plan& p : s.plans) {
    SCOPED_TRACE(layout.source + ": anchor " + std::to_string(p.anchor_id));
    const auto m = geometry::relation_between(fp.at(p.anchor_id), fp.at(s.object_id));
    EXPECT_EQ(m.relation, p.relation) << to_string(m.relation) << " vs " << to_string(p.relation);
    EXPECT_LE(m.gap, gap_limit);
    EXPECT_EQ(p.relation == Relation::On, on.at(s.object_id) == p.anchor_id);
    ASSERT_NE(s.scene.frame.classes.count(p.anchor_id), 0u);
    EXPECT_EQ(p.anchor_class, s.scene.frame.classes.at(p.anchor_id));
  }
}

void check_subsets(const Sample& s) {
  ASSERT_FALSE(s.subsets.empty());
  for (const PlanSubset& sub : s.subsets) {
    ASSERT_GE(sub.indices.size(), 1u);
    ASSERT_LE(sub.indices.size(), 3u);
    ASSERT_EQ(sub.indices.size(), sub.plans.size());
    for (std::size_t k = 0; k < sub.indices.size(); ++k) {
      ASSERT_LT(sub.indices[k], s.plans.size());
      if (k > 0) {
        EXPECT_LT(sub.indices[k - 1], sub.indices[k]);
      }
      EXPECT_EQ(sub.plans[k].anchor_id, s.plans[sub.indices[k]].anchor_id);
      EXPECT_EQ(sub.plans[k].relation, s.plans[sub.indices[k]].relation);
    }
  }
}

void check_instructions(const Sample& s) {
  ASSERT_FALSE(s.instructions.empty());
  std::set<std::size_t> covered;
  for (const Instruction& in : s.instructions) {
    ASSERT_LT(in.subset, s.subsets.size());
    covered.insert(in.subset);
    EXPECT_NE(in.text.find(s.object_category), std::string::npos) << in.text;
    for (const Plan& p : s.subsets[in.subset].plans)
      EXPECT_NE(in.text.find(p.anchor_class), std::string::npos) << in.text << " lacks " << p.anchor_class;
  }
  EXPECT_EQ(covered.size(), s.subsets.size());
}

void check_arrays(const Sample& s) {
  EXPECT_EQ(s.scene_points.cols(), 2048);
  EXPECT_EQ(s.scene_instances.size(), 2048);
  EXPECT_EQ(s.object_points.cols(), 512);
  ASSERT_EQ(s.affordance.size(), s.plans.size());
  const Eigen::VectorXd expect = gopla::affordance_labels(s.scene_points, s.target_support);
  for (const Eigen::VectorXd& a : s.affordance) {
    ASSERT_EQ(a.size(), 2048);
    EXPECT_LE((a - expect).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_GE(a.minCoeff(), 0.0);
    EXPECT_LE(a.maxCoeff(), 1.0);
  }
  for (Eigen::Index i = 0; i < s.scene_instances.size(); ++i) ASSERT_NE(s.scene_instances[i], s.object_id);
}

}  // namespace

TEST(Plans, MugRightOfKeyboard) {
  const auto l = mug_keyboard();
  const std::vector<std::pair<int, Relation>> expect{{2, Relation::Right}};
  EXPECT_EQ(pairs(consistent_plans(l, 3)), expect);
  const Sample s = make_sample(l, 5, place(3));
  EXPECT_EQ(pairs(s.plans), expect);
  EXPECT_EQ(s.plans[0].anchor_class, "keyboard");
  // From the keyboard's side: left of the mug, right-front of the lamp (5.5 cm apart in y).
  EXPECT_EQ(pairs(consistent_plans(l, 2)),
            (std::vector<std::pair<int, Relation>>{{3, Relation::Left}, {4, Relation::RightFront}}));
  check_relations(l, s);
}

TEST(Plans, MugOnBook) {
  const auto l = mug_on_book();
  const std::vector<std::pair<int, Relation>> expect{{2, Relation::On}, {4, Relation::Left}};
  EXPECT_EQ(pairs(consistent_plans(l, 3)), expect);
  const Sample s = make_sample(l, 1, place(3));
  EXPECT_EQ(pairs(s.plans), expect);
  check_relations(l, s);
  // The book carries the mug: it cannot be the object to place.
  EXPECT_THROW((void)make_sample(l, 1, place(2)), InputError);
  EXPECT_THROW((void)remove_object(l, 2), InputError);
  EXPECT_THROW((void)remove_object(l, 9), InputError);
  EXPECT_EQ(placeable_objects(l), (std::vector<int>{3, 4}));
}

TEST(Plans, ForkLeftOfPlate) {
  const auto l = fork_plate();
  const std::vector<std::pair<int, Relation>> expect{{2, Relation::Left}};
  EXPECT_EQ(pairs(consistent_plans(l, 3)), expect);
  const Sample s = make_sample(l, 2, place(3));
  EXPECT_EQ(pairs(s.plans), expect);
  check_relations(l, s);
  // A tighter gap limit drops the plate (the gap is about 5 cm).
  EXPECT_TRUE(consistent_plans(l, 3, 0.03).empty());
}

TEST(Plans, GapLimitAndBetween) {
  const auto l = two_mugs();
  const std::vector<std::pair<int, Relation>> expect{{2, Relation::Right}, {3, Relation::Left}};
  EXPECT_EQ(pairs(consistent_plans(l, 4)), expect);
  EXPECT_TRUE(opposite(Relation::Right, Relation::Left));
  EXPECT_TRUE(opposite(Relation::LeftBehind, Relation::RightFront));
  EXPECT_FALSE(opposite(Relation::Left, Relation::Behind));
}

TEST(Plans, RelationsAgreeWithGeometryOnDemos) {
  for (const DemoSample& d : demo_samples()) check_relations(d.layout, d.sample);
}

TEST(Subsets, SizesAndMembership) {
  for (const auto& l : {mug_keyboard(), mug_on_book(), fork_plate(), two_mugs()}) {
    for (std::uint64_t seed = 0; seed < 4; ++seed) check_subsets(make_sample(l, seed));
  }
  std::set<std::size_t> sizes;
  for (const DemoSample& d : demo_samples()) {
    check_subsets(d.sample);
    for (const auto& sub : d.sample.subsets) sizes.insert(sub.indices.size());
  }
  EXPECT_EQ(sizes, (std::set<std::size_t>{1, 2, 3}));
}

TEST(Affordance, FormulaAndPeakAtTheGroundTruth) {
  for (const auto& [l, id] : std::vector<std::pair<geometry::Layout, int>>{
           {mug_keyboard(), 3}, {mug_on_book(), 3}, {fork_plate(), 3}, {two_mugs(), 4}}) {
    SCOPED_TRACE(l.source);
    const Sample s = make_sample(l, 7, place(id));
    check_arrays(s);
    const Eigen::Matrix3Xf& P = s.scene_points;
    // Point spacing: the median nearest-neighbour distance of the 2048 points.
    std::vector<double> nn;
    for (Eigen::Index i = 0; i < P.cols(); ++i) {
      double best = 1e9;
      for (Eigen::Index j = 0; j < P.cols(); ++j)
        if (j != i) best = std::min(best, static_cast<double>((P.col(i) - P.col(j)).squaredNorm()));
      nn.push_back(std::sqrt(best));
    }
    std::nth_element(nn.begin(), nn.begin() + static_cast<std::ptrdiff_t>(nn.size() / 2), nn.end());
    const double spacing = nn[nn.size() / 2];
    EXPECT_GT(spacing, 0.002);
    EXPECT_LT(spacing, 0.05);
    Eigen::Index best = 0;
    const double peak = s.affordance[0].maxCoeff(&best);
    const double d = (P.col(best).cast<double>() - s.target_support).norm();
    EXPECT_LE(d, spacing) << "nearest point " << d << " m from the GT, spacing " << spacing;
    EXPECT_GE(peak, 1.0 - std::pow(spacing * 1000.0, 0.95) / 200.0);
    // The formula at every point, recomputed.
    for (Eigen::Index i = 0; i < P.cols(); ++i) {
      const double dm = (P.col(i).cast<double>() - s.target_support).norm() * 1000.0;
      ASSERT_NEAR(s.affordance[0][i], 1.0 - std::min(std::pow(dm, 0.95), 200.0) / 200.0, 1e-9);
    }
    // Points 20 cm away or more are 0; the table under a table placement is at the target's height.
    EXPECT_EQ(s.affordance[0].minCoeff(), 0.0);
    if (s.plans[0].relation != Relation::On) {
      EXPECT_NEAR(s.target_support.z(), 0.0, 0.01);
    }
  }
  // A point at the target is 1, one at 200^(1/0.95) mm is 0.
  Eigen::Matrix3Xf pts(3, 3);
  pts << 0, 0.01, std::pow(200.0f, 1.0f / 0.95f) / 1000.0f, 0, 0, 0, 0, 0, 0;
  const Eigen::VectorXd a = gopla::affordance_labels(pts, Eigen::Vector3d::Zero());
  EXPECT_DOUBLE_EQ(a[0], 1.0);
  EXPECT_NEAR(a[1], 1.0 - std::pow(10.0, 0.95) / 200.0, 1e-7);  // 0.01f
  EXPECT_NEAR(a[2], 0.0, 1e-6);
}

TEST(Pose, CameraFrameAndRemoval) {
  const auto l = mug_on_book();
  const Sample s = make_sample(l, 3, place(3));
  const Removal r = remove_object(l, 3);
  // The poses the labels use are those render_layout gives the full layout.
  const geometry::RenderedLayout full = geometry::render_layout(l);
  EXPECT_TRUE(full.T_world_object[1].isApprox(r.T_world_object, 1e-9));
  EXPECT_TRUE(full.T_world_camera.isApprox(r.T_world_camera, 1e-9));
  EXPECT_TRUE(full.T_world_camera.isApprox(s.T_world_camera, 1e-9));
  EXPECT_TRUE(r.T_CO.isApprox(s.T_CO, 1e-9));
  EXPECT_NEAR(r.T_world_object.translation().z(), 0.04, 1e-3);  // on the book's top
  // T_CO maps the object's origin to the GT position in the camera frame.
  const Eigen::Vector3d gt_world(0.0, 0.0, r.T_world_object.translation().z());
  const Eigen::Vector3d in_camera = full.T_world_camera.inverse() * gt_world;
  EXPECT_LT((s.T_CO * Eigen::Vector3d::Zero() - in_camera).norm(), 1e-9);
  EXPECT_GT(in_camera.z(), 0.3);  // in front of the camera
  // ... and the support frame's target is that point.
  EXPECT_LT((s.scene.support.T_camera_support * s.target_support - in_camera).norm(), 1e-9);
  EXPECT_NEAR(s.pose_table.x(), 0.0, 1e-12);
  EXPECT_NEAR(s.pose_table.z(), 0.0, 1e-12);
  EXPECT_NEAR(s.pose_support.z(), 0.0, 0.02);  // the fitted frame is level with the table's axes
  // The layout without the object; the support and the other objects unchanged.
  ASSERT_EQ(r.layout.objects.size(), 2u);
  EXPECT_EQ(r.layout.objects[0].id, 2);
  EXPECT_EQ(r.layout.objects[1].id, 4);
  EXPECT_EQ(r.layout.support_id, l.support_id);
  EXPECT_EQ(r.object.id, 3);
  EXPECT_EQ(r.model.surface.cols(), 512);
  EXPECT_EQ(s.scene.frame.classes.count(3), 0u);
  EXPECT_EQ(s.object_category, "mug");
  EXPECT_EQ(s.object_model, "procedural:mug:33");
  // The object cloud is the model's surface: object frame, resting on z = 0, centred.
  EXPECT_GE(s.object_points.row(2).minCoeff(), -1e-5f);
  EXPECT_NEAR(s.object_points.row(2).maxCoeff(), 0.10f, 1e-3f);
  EXPECT_LT(s.object_points.row(0).cwiseAbs().maxCoeff(), 0.05f);
}

TEST(Instructions, AnchorsColoursAndBetween) {
  const auto l = two_mugs();
  bool between = false;
  for (std::uint64_t seed = 0; seed < 6; ++seed) {
    LabelOptions o = place(4);
    o.subset_count = 3;
    const Sample s = make_sample(l, seed, o);
    check_instructions(s);
    for (const Instruction& in : s.instructions) {
      // Two mugs: each is named by its colour.
      const bool red = in.text.find("red mug") != std::string::npos;
      const bool blue = in.text.find("blue mug") != std::string::npos;
      EXPECT_TRUE(red || blue) << in.text;
      EXPECT_EQ(in.text.find("the mug"), std::string::npos) << in.text;
      if (in.form == "between") {
        between = true;
        EXPECT_NE(in.text.find("between the"), std::string::npos) << in.text;
        EXPECT_TRUE(red && blue) << in.text;
      }
    }
  }
  EXPECT_TRUE(between);
  // A single keyboard carries no colour word.
  EXPECT_EQ(anchor_phrase(mug_keyboard(), 2), "the keyboard");
  EXPECT_EQ(colour_name({250, 10, 10}), "red");
  // Uncoloured duplicates: by their place among their kind; same colours do not tell them apart.
  auto bottles = with("bottles", {object(2, "bottle", -0.2, 0.0, {0.08, 0.08, 0.25}),
                                  object(3, "bottle", 0.0, 0.0, {0.08, 0.08, 0.25}),
                                  object(4, "bottle", 0.2, 0.0, {0.08, 0.08, 0.25})});
  EXPECT_EQ(anchor_phrase(bottles, 2), "the leftmost bottle");
  EXPECT_EQ(anchor_phrase(bottles, 3), "the bottle");
  EXPECT_EQ(anchor_phrase(bottles, 4), "the rightmost bottle");
  const Appearance green{{2, "green"}, {3, "green"}, {4, "red"}};
  EXPECT_EQ(anchor_phrase(bottles, 2, green), "the leftmost bottle");
  EXPECT_EQ(anchor_phrase(bottles, 4, green), "the red bottle");
  // Which of them an instruction can single out (the benchmark keeps only those).
  EXPECT_TRUE(anchor_is_distinct(bottles, 2));
  EXPECT_FALSE(anchor_is_distinct(bottles, 3));
  EXPECT_TRUE(anchor_is_distinct(bottles, 3, {{2, "green"}, {3, "red"}, {4, "green"}}));
  EXPECT_TRUE(anchor_is_distinct(mug_keyboard(), 2));
  EXPECT_FALSE(anchor_is_distinct(mug_keyboard(), 99));
  EXPECT_EQ(anchor_phrase(mug_keyboard(), 3, {}, "mug"), "the other mug");
  for (const DemoSample& d : demo_samples()) check_instructions(d.sample);
  // The mug-right-of-keyboard sample says so.
  const Sample s = make_sample(mug_keyboard(), 0, place(3));
  for (const Instruction& in : s.instructions) {
    EXPECT_NE(in.text.find("right"), std::string::npos) << in.text;
    EXPECT_NE(in.text.find("mug"), std::string::npos) << in.text;
  }
}

TEST(Determinism, SameSeedSameSample) {
  const auto l = geometry::read_layout(demo_files().at(0));
  const Sample a = make_sample(l, 42);
  const Sample b = make_sample(l, 42);
  EXPECT_EQ(sample_to_json(a).dump(), sample_to_json(b).dump());
  EXPECT_EQ(a.scene_points, b.scene_points);
  EXPECT_EQ(a.object_points, b.object_points);
  // Different seeds pick different objects on a demo.
  std::set<int> chosen;
  for (std::uint64_t seed = 0; seed < 12; ++seed) chosen.insert(choose_object(l, seed));
  EXPECT_GE(chosen.size(), 3u);
  EXPECT_EQ(choose_object(l, 42), a.object_id);
  for (int id : chosen) EXPECT_FALSE(consistent_plans(l, id).empty());
}

TEST(Prints, EachObjectByItsCategorysShareAndItsOwnSeed) {
  const auto table = geometry::CategoryTable::load(geometry::CategoryTable::default_file());
  geometry::Layout l;
  for (int id = 2; id < 42; ++id)
    l.objects.push_back(object(id, id % 2 == 0 ? "cereal box" : "fork", 0, 0, {0.1, 0.1, 0.1}));
  l.objects.push_back(object(50, "no such category", 0, 0, {0.1, 0.1, 0.1}));
  geometry::Layout a = l;
  print_surfaces(a, table, 9);
  for (const auto& o : a.objects) EXPECT_EQ(o.print.has_value(), o.category == "cereal box") << o.category;
  // Another layout with one object fewer: the others keep their prints.
  geometry::Layout b = l;
  b.objects.erase(b.objects.begin());
  print_surfaces(b, table, 9);
  for (std::size_t k = 0; k < b.objects.size(); ++k) EXPECT_EQ(b.objects[k].print, a.objects[k + 1].print);
  geometry::Layout c = l;
  print_surfaces(c, table, 10);
  EXPECT_NE(c.objects[0].print, a.objects[0].print);
  // A print already given stays; the layout file keeps it.
  c.objects[0].print = 77;
  print_surfaces(c, table, 11);
  EXPECT_EQ(c.objects[0].print, 77U);
  EXPECT_NE(geometry::layout_to_yaml(c).find("print: 77 }"), std::string::npos);
}

TEST(Json, EverythingButTheArrays) {
  const Sample s = make_sample(mug_on_book(), 9, place(3));
  const nlohmann::json j = sample_to_json(s);
  EXPECT_EQ(j.at("seed"), 9);
  EXPECT_EQ(j.at("object").at("category"), "mug");
  EXPECT_EQ(j.at("plans").size(), 2u);
  EXPECT_EQ(j.at("plans")[0].at("relation"), "on");
  EXPECT_EQ(j.at("plans")[0].at("anchor_class"), "book");
  EXPECT_EQ(j.at("subsets").size(), s.subsets.size());
  EXPECT_EQ(j.at("instructions").size(), s.instructions.size());
  EXPECT_EQ(j.at("arrays").at("scene_points"), 2048);
  EXPECT_EQ(j.at("pose").at("T_CO").size(), 4u);
  EXPECT_DOUBLE_EQ(j.at("pose").at("T_CO")[0][3].get<double>(), s.T_CO.translation().x());
  EXPECT_LT(j.dump().size(), 20000u);
}

TEST(Demos, EverySampleIsComplete) {
  const auto& all = demo_samples();
  ASSERT_EQ(all.size(), demo_files().size());
  ASSERT_GE(all.size(), 18u);
  double total = 0;
  std::size_t plans = 0;
  for (const DemoSample& d : all) {
    SCOPED_TRACE(d.layout.source);
    ASSERT_FALSE(d.sample.plans.empty());
    check_arrays(d.sample);
    plans += d.sample.plans.size();
    total += d.seconds;
    EXPECT_EQ(d.sample.layout.objects.size() + 1, d.layout.objects.size());
    std::printf("%-28s place %-10s (id %2d): %zu plans, %zu subsets, %zu instructions, %.2f s; \"%s\"\n",
                d.layout.source.substr(d.layout.source.rfind('/') + 1).c_str(),
                d.sample.object_category.c_str(), d.sample.object_id, d.sample.plans.size(),
                d.sample.subsets.size(), d.sample.instructions.size(), d.seconds,
                d.sample.instructions.front().text.c_str());
  }
  std::printf("%zu demos: %.2f plans per sample, %.3f s per sample\n", all.size(),
              static_cast<double>(plans) / static_cast<double>(all.size()),
              total / static_cast<double>(all.size()));
}
