// Collision refinement: overlapping objects pushed apart with little motion,
// checked by an FCL test written here (not the library's colliding_pairs).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "gopla/datagen/crossover.hpp"
#include "gopla/datagen/mutation.hpp"
#include "gopla/datagen/refinement.hpp"
#include "gopla/datagen/rng.hpp"
#include "gopla/datagen/scene_graph.hpp"
#include "gopla/geometry/categories.hpp"
#include "gopla/geometry/collision.hpp"
#include "gopla/geometry/mesh_io.hpp"
#include "gopla/geometry/procedural.hpp"

namespace gopla::datagen {
namespace {

using geometry::Layout;
using geometry::LayoutObject;

// --- the independent check ----------------------------------------------------

Mesh mesh_of(const LayoutObject& o) {
  Mesh mesh = geometry::make_procedural_mesh(o.category, o.seed);
  if (!o.size) return mesh;
  const Eigen::Vector3f have = mesh.bounds().sizes();
  const Eigen::Vector3f s = o.size->cast<float>().cwiseQuotient(have.cwiseMax(1e-6f));
  mesh.vertices = s.asDiagonal() * mesh.vertices;
  return geometry::rest_on_ground(std::move(mesh));
}

struct Placed {
  int id, on;
  Mesh mesh;
  Eigen::Isometry3d T;
};

std::vector<Placed> place(const Layout& layout) {
  std::map<int, const LayoutObject*> by_id;
  for (const auto& o : layout.objects) by_id[o.id] = &o;
  std::vector<Placed> out;
  for (const auto& o : layout.objects) {
    Placed p{o.id, o.on, mesh_of(o), Eigen::Isometry3d::Identity()};
    double z = 0;
    if (o.on != 0) z = mesh_of(*by_id.at(o.on)).bounds().max().z();
    p.T.linear() = Eigen::AngleAxisd(o.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    p.T.translation() << o.position.x(), o.position.y(), z;
    out.push_back(std::move(p));
  }
  return out;
}

// Pairs of ids whose meshes touch or overlap (a top against its own base excepted).
std::vector<std::pair<int, int>> fcl_collisions(const Layout& layout) {
  const std::vector<Placed> placed = place(layout);
  std::vector<geometry::CollisionMesh> meshes;
  std::vector<Eigen::AlignedBox3d> boxes;
  for (const Placed& p : placed) {
    meshes.emplace_back(p.mesh);
    Eigen::AlignedBox3d box;
    const Eigen::AlignedBox3d local = p.mesh.bounds().cast<double>();
    for (int c = 0; c < 8; ++c)
      box.extend(p.T * local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
    boxes.push_back(box);
  }
  std::vector<std::pair<int, int>> out;
  for (std::size_t i = 0; i < placed.size(); ++i) {
    for (std::size_t j = i + 1; j < placed.size(); ++j) {
      const Placed &a = placed[i], &b = placed[j];
      if (a.on == b.id || b.on == a.id || !boxes[i].intersects(boxes[j])) continue;
      geometry::CollisionWorld world;
      world.add_mesh(meshes[j], b.T, b.id);
      if (world.collides(meshes[i], {a.T})[0]) out.emplace_back(std::min(a.id, b.id), std::max(a.id, b.id));
    }
  }
  return out;
}

// How far any footprint corner passes the table's edge (m).
double worst_overhang(const Layout& layout) {
  double worst = -1;
  for (const Placed& p : place(layout)) {
    const Eigen::AlignedBox3f box = p.mesh.bounds();
    for (int c = 0; c < 4; ++c) {
      const Eigen::Vector3d corner(c & 1 ? box.max().x() : box.min().x(),
                                   c & 2 ? box.max().y() : box.min().y(), 0);
      const Eigen::Vector3d w = p.T * corner;
      worst = std::max({worst, std::abs(w.x()) - 0.5 * layout.support_size.x(),
                        std::abs(w.y()) - 0.5 * layout.support_size.y()});
    }
  }
  return worst;
}

// --- fixtures ---------------------------------------------------------------

LayoutObject box(int id, double x, double y, const Eigen::Vector3d& size, double yaw = 0, int on = 0) {
  LayoutObject o;
  o.id = id;
  o.category = "box";
  o.position = {x, y};
  o.yaw = yaw;
  o.size = size;
  o.on = on;
  o.seed = static_cast<std::uint64_t>(id);
  return o;
}

Layout table(double w, double d, std::vector<LayoutObject> objects) {
  Layout l;
  l.source = "test";
  l.support_size = {w, d};
  l.objects = std::move(objects);
  l.support_id = 1;
  return l;
}

const LayoutObject& find(const Layout& l, int id) {
  for (const auto& o : l.objects)
    if (o.id == id) return o;
  throw std::runtime_error("no object " + std::to_string(id));
}

std::vector<std::string> train_demos() {
  std::ifstream in(std::string(GOPLA_SOURCE_DIR) + "/data/demos/index.yaml");
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    const auto f = line.find("file: "), s = line.find("split: train");
    if (f == std::string::npos || s == std::string::npos) continue;
    const auto end = line.find(',', f);
    out.push_back(std::string(GOPLA_SOURCE_DIR) + "/data/demos/" + line.substr(f + 6, end - f - 6));
  }
  return out;
}

const geometry::CategoryTable& categories() {
  static const geometry::CategoryTable t =
      geometry::CategoryTable::load(geometry::CategoryTable::default_file());
  return t;
}

// Augmentation `k`: a crossover of two train demos (p_c = 1), then mutation.
Layout augmented(int k) {
  static const std::vector<std::string> files = train_demos();
  static std::vector<Layout> demos;
  if (demos.empty())
    for (const auto& f : files) demos.push_back(geometry::read_layout(f));
  Rng rng(Rng::derive(20240611, static_cast<std::uint64_t>(k)));
  const auto a = rng.below(demos.size());
  auto b = rng.below(demos.size() - 1);
  if (b >= a) ++b;
  CrossoverOptions co;
  co.probability = 1.0;
  const CrossoverResult r = crossover(build_scene_graph(demos[a]), build_scene_graph(demos[b]), rng, co);
  Layout child = layout_from_graph(k % 2 == 0 ? r.first : r.second);
  MutationOptions mo;
  mo.probability = 0.3;
  return mutate(child, categories(), rng, mo).layout;
}

// --- tests ---------------------------------------------------------------------

TEST(Refinement, SeparatesTwoOverlappingBoxesWithLittleMotion) {
  const Eigen::Vector3d s(0.10, 0.10, 0.10);
  const Layout in = table(1.0, 0.8, {box(2, 0.0, 0.0, s), box(3, 0.08, 0.01, s)});  // 2 cm overlap in x
  ASSERT_EQ(fcl_collisions(in).size(), 1u);
  const RefinementResult r = refine_collisions(in);
  EXPECT_EQ(r.report.colliding_before, (std::vector<int>{2, 3}));
  EXPECT_TRUE(r.report.colliding_after.empty());
  EXPECT_TRUE(r.report.dropped.empty());
  ASSERT_EQ(r.layout.objects.size(), 2u);
  EXPECT_TRUE(fcl_collisions(r.layout).empty());
  EXPECT_TRUE(colliding_pairs(r.layout).empty());
  // The relative displacement: along +x (box 3 away from box 2), about the overlap.
  const Eigen::Vector2d before = in.objects[1].position - in.objects[0].position;
  const Eigen::Vector2d after = find(r.layout, 3).position - find(r.layout, 2).position;
  const Eigen::Vector2d d = after - before;
  EXPECT_GT(d.x(), 0.02);
  EXPECT_LT(d.x(), 0.05);
  EXPECT_LT(std::abs(d.y()), 0.3 * d.x());
  double moved = 0;
  for (int i = 0; i < 2; ++i) moved += (r.layout.objects[i].position - in.objects[i].position).norm();
  EXPECT_LT(moved, 0.05);
  for (int i = 0; i < 2; ++i) EXPECT_LT(std::abs(r.layout.objects[i].yaw - in.objects[i].yaw), 0.2);
  EXPECT_FALSE(r.report.moved.empty());
  EXPECT_GT(r.report.iterations, 0);
}

TEST(Refinement, LeavesACollisionFreeLayoutUnchanged) {
  const Layout in =
      geometry::read_layout(std::string(GOPLA_SOURCE_DIR) + "/data/demos/office-desk-right.yaml");
  ASSERT_TRUE(fcl_collisions(in).empty());
  const RefinementResult r = refine_collisions(in);
  EXPECT_TRUE(r.report.colliding_before.empty());
  EXPECT_TRUE(r.report.moved.empty());
  EXPECT_TRUE(r.report.dropped.empty());
  EXPECT_EQ(r.report.iterations, 0);
  ASSERT_EQ(r.layout.objects.size(), in.objects.size());
  EXPECT_EQ(r.layout.source, in.source);
  EXPECT_EQ(r.layout.support_id, in.support_id);
  EXPECT_EQ(r.layout.support_size, in.support_size);
  for (std::size_t i = 0; i < in.objects.size(); ++i) {
    const auto &a = in.objects[i], &b = r.layout.objects[i];
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.category, b.category);
    EXPECT_EQ(std::memcmp(a.position.data(), b.position.data(), sizeof(double) * 2), 0);
    EXPECT_EQ(std::memcmp(&a.yaw, &b.yaw, sizeof(double)), 0);
    EXPECT_EQ(a.size.has_value(), b.size.has_value());
    if (a.size) {
      EXPECT_EQ(std::memcmp(a.size->data(), b.size->data(), sizeof(double) * 3), 0);
    }
    EXPECT_EQ(a.on, b.on);
    EXPECT_EQ(a.seed, b.seed);
  }
}

TEST(Refinement, DropsAnObjectTrappedBetweenWalls) {
  // Two walls from the table's edges inward, a slab overlapping both by 4 cm;
  // the walls cannot leave the table, the slab cannot get out between them.
  const Eigen::Vector3d wall(0.10, 0.30, 0.10);
  const Layout in = table(0.30, 0.40,
                          {box(2, -0.10, 0.0, wall), box(3, 0.10, 0.0, wall),
                           box(4, 0.0, 0.0, Eigen::Vector3d(0.18, 0.30, 0.05))});
  ASSERT_EQ(fcl_collisions(in).size(), 2u);
  const RefinementResult r = refine_collisions(in);
  EXPECT_EQ(r.report.colliding_before, (std::vector<int>{2, 3, 4}));
  EXPECT_EQ(r.report.dropped, (std::vector<int>{4}));
  ASSERT_EQ(r.layout.objects.size(), 2u);
  EXPECT_EQ(r.layout.objects[0].id, 2);
  EXPECT_EQ(r.layout.objects[1].id, 3);
  EXPECT_TRUE(fcl_collisions(r.layout).empty());
  EXPECT_LE(worst_overhang(r.layout), 0.001);
}

TEST(Refinement, KeepsObjectsOnTheSupport) {
  // Box 2 against the right edge, box 3 pressing into it from the left: 3 must
  // give way; box 4 hangs 3 cm over the back edge and is brought back on.
  const Eigen::Vector3d s(0.10, 0.10, 0.10);
  const Layout in = table(0.8, 0.6, {box(2, 0.35, 0.0, s), box(3, 0.27, 0.0, s), box(4, -0.2, 0.28, s)});
  ASSERT_GT(worst_overhang(in), 0.02);
  const RefinementResult r = refine_collisions(in);
  EXPECT_EQ(r.report.off_support_before, (std::vector<int>{4}));
  EXPECT_TRUE(r.report.dropped.empty());
  ASSERT_EQ(r.layout.objects.size(), 3u);
  EXPECT_TRUE(fcl_collisions(r.layout).empty());
  EXPECT_LE(worst_overhang(r.layout), 0.001);
  EXPECT_LT((find(r.layout, 4).position - Eigen::Vector2d(-0.2, 0.28)).norm(), 0.06);
}

TEST(Refinement, MovesAStackAsOne) {
  // A tray (box) with a box on it, overlapping a third box: the tray and its
  // load move together (the load keeps its offset in the tray's frame).
  const Layout in = table(1.0, 0.8,
                          {box(2, 0.0, 0.0, Eigen::Vector3d(0.30, 0.20, 0.02)),
                           box(3, 0.05, 0.02, Eigen::Vector3d(0.08, 0.08, 0.08), 0.3, 2),
                           box(4, 0.19, 0.0, Eigen::Vector3d(0.10, 0.10, 0.10))});
  ASSERT_EQ(fcl_collisions(in).size(), 1u);
  const RefinementResult r = refine_collisions(in);
  EXPECT_TRUE(r.report.dropped.empty());
  ASSERT_EQ(r.layout.objects.size(), 3u);
  EXPECT_TRUE(fcl_collisions(r.layout).empty());
  const auto &tray0 = find(in, 2), &load0 = find(in, 3), &tray = find(r.layout, 2), &load = find(r.layout, 3);
  const Eigen::Rotation2Dd R0(-tray0.yaw), R(-tray.yaw);
  EXPECT_NEAR(((R * (load.position - tray.position)) - (R0 * (load0.position - tray0.position))).norm(), 0,
              1e-9);
  EXPECT_NEAR((load.yaw - tray.yaw) - (load0.yaw - tray0.yaw), 0, 1e-9);
}

TEST(Refinement, IsDeterministic) {
  for (int k : {4}) {
    const Layout in = augmented(k);
    const RefinementResult a = refine_collisions(in), b = refine_collisions(in);
    EXPECT_EQ(a.report.colliding_before, b.report.colliding_before);
    EXPECT_EQ(a.report.moved, b.report.moved);
    EXPECT_EQ(a.report.dropped, b.report.dropped);
    EXPECT_EQ(a.report.iterations, b.report.iterations);
    ASSERT_EQ(a.layout.objects.size(), b.layout.objects.size());
    for (std::size_t i = 0; i < a.layout.objects.size(); ++i) {
      EXPECT_EQ(a.layout.objects[i].id, b.layout.objects[i].id);
      EXPECT_EQ(a.layout.objects[i].position, b.layout.objects[i].position);
      EXPECT_EQ(a.layout.objects[i].yaw, b.layout.objects[i].yaw);
    }
  }
}

TEST(Refinement, AugmentedDemosEndCollisionFree) {
  int scenes_before = 0, scenes_after = 0, objects = 0, objects_colliding = 0, dropped = 0, moved = 0;
  double seconds = 0;
  for (int k = 0; k < 20; ++k) {
    const Layout in = augmented(k);
    const auto before = fcl_collisions(in);
    std::set<int> ids;
    for (const auto& [a, b] : before) ids.insert({a, b});
    scenes_before += before.empty() ? 0 : 1;
    objects += static_cast<int>(in.objects.size());
    objects_colliding += static_cast<int>(ids.size());
    const auto t0 = std::chrono::steady_clock::now();
    const RefinementResult r = refine_collisions(in);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto after = fcl_collisions(r.layout);
    scenes_after += after.empty() ? 0 : 1;
    EXPECT_TRUE(after.empty()) << "augmentation " << k << ": " << after.size() << " colliding pairs left";
    EXPECT_LE(worst_overhang(r.layout), 0.0011) << "augmentation " << k;
    if (std::getenv("GOPLA_REFINE_VERBOSE")) {
      std::printf(
          "  %2d: %zu objects, %zu pairs before, %zu ids after the passes, %zu dropped, %d passes, %d evals, "
          "%.3f s\n",
          k, in.objects.size(), before.size(), r.report.colliding_after.size(), r.report.dropped.size(),
          r.report.passes, r.report.iterations,
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      std::printf("      after:");
      for (int id : r.report.colliding_after) std::printf(" %d %s", id, find(in, id).category.c_str());
      std::printf("; dropped:");
      for (int id : r.report.dropped) std::printf(" %d", id);
      std::printf("; off support before:");
      for (int id : r.report.off_support_before)
        std::printf(" %d %s (on %d)", id, find(in, id).category.c_str(), find(in, id).on);
      std::printf("\n");
      for (const auto& [a, b] : before)
        std::printf("      %d %s - %d %s\n", a, find(in, a).category.c_str(), b,
                    find(in, b).category.c_str());
    }
    dropped += static_cast<int>(r.report.dropped.size());
    moved += static_cast<int>(r.report.moved.size());
    EXPECT_EQ(r.layout.objects.size() + r.report.dropped.size(), in.objects.size());
  }
  std::printf(
      "augmented demos: %d/20 scenes and %d/%d objects in collision before, %d/20 scenes after; "
      "%d moved, %d dropped; %.3f s per scene\n",
      scenes_before, objects_colliding, objects, scenes_after, moved, dropped, seconds / 20);
  EXPECT_GT(scenes_before, 0);  // the augmentations do collide
}

}  // namespace
}  // namespace gopla::datagen
