// Scene graphs of layouts (eqs. 5-6): hand-made desks with expected edges,
// random layouts (a tree over all objects), determinism, the way back.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "fixtures.hpp"
#include "gopla/datagen/scene_graph.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::datagen {
namespace {

using test::desk;
using test::object;

std::map<int, SceneEdge> by_child(const SceneGraph& g) {
  std::map<int, SceneEdge> out;
  for (const SceneEdge& e : edges(g)) out[e.child_id] = e;
  return out;
}

TEST(SceneGraph, DeskHasTheExpectedRootEdgesAndRelations) {
  const SceneGraph g = build_scene_graph(desk());
  ASSERT_EQ(g.size(), 7u);
  EXPECT_EQ(g.nodes[0].object.category, "keyboard");
  EXPECT_EQ(g.nodes[0].parent, -1);
  EXPECT_NEAR(g.centre.x(), -0.88 / 7, 1e-12);
  EXPECT_NEAR(g.centre.y(), 0.59 / 7, 1e-12);
  const auto e = by_child(g);
  ASSERT_EQ(e.size(), 6u);
  struct Expected {
    int child, parent;
    Relation relation;
  };
  const std::vector<Expected> expected{{4, 2, Relation::RightBehind},  // mug behind-right of the keyboard
                                       {3, 2, Relation::Right},        // mouse right of the keyboard
                                       {5, 4, Relation::Left},         // monitor: nearest node is the mug
                                       {7, 5, Relation::LeftFront},    // notebook
                                       {8, 7, Relation::On},           // pen on the notebook
                                       {6, 7, Relation::Front}};       // phone in front of the notebook
  for (const auto& x : expected) {
    ASSERT_EQ(e.count(x.child), 1u) << x.child;
    EXPECT_EQ(e.at(x.child).parent_id, x.parent) << "child " << x.child;
    EXPECT_EQ(e.at(x.child).relation, x.relation)
        << "child " << x.child << ": " << to_string(e.at(x.child).relation);
  }
  // Attachment order of eq. 6 (nearest to the graph first; the pen, 2.2 cm
  // from the notebook, comes before the phone).
  std::vector<int> order;
  for (const auto& n : g.nodes) order.push_back(n.object.id);
  EXPECT_EQ(order, (std::vector<int>{2, 4, 3, 5, 7, 8, 6}));
  // Offsets: child − parent, in the table frame (not rotated by the parent's yaw 0.4 of the mug).
  EXPECT_NEAR(e.at(5).offset.x(), -0.27, 1e-12);
  EXPECT_NEAR(e.at(5).offset.y(), 0.08, 1e-12);
  EXPECT_NEAR(e.at(3).offset.x(), 0.28, 1e-12);
  EXPECT_NEAR(e.at(3).offset.y(), 0.0, 1e-12);
}

TEST(SceneGraph, SupportCentreChoosesTheObjectNearestTheTableCentre) {
  geometry::Layout l;
  l.objects = {object(2, "mug", 0.05, 0.02), object(3, "plate", 0.5, 0.3), object(4, "bowl", 0.45, 0.25),
               object(5, "fork", 0.55, 0.28)};
  EXPECT_EQ(build_scene_graph(l).nodes[0].object.id, 4);  // mean (0.3875, 0.2125): the bowl
  EXPECT_EQ(build_scene_graph(l, {SceneCentre::Support}).nodes[0].object.id, 2);
}

TEST(SceneGraph, TiesGoToTheSmallerId) {
  // Two objects symmetric about the centre: the smaller id is the root; two
  // equidistant candidates: the smaller id is attached first, to the nearer
  // node with the smaller id.
  geometry::Layout l;
  l.objects = {object(9, "cup", 0.1, 0.0), object(4, "cup", -0.1, 0.0), object(7, "pen", 0.0, 0.3),
               object(5, "pen", 0.0, -0.3)};
  const SceneGraph g = build_scene_graph(l);
  std::vector<int> order;
  for (const auto& n : g.nodes) order.push_back(n.object.id);
  EXPECT_EQ(order, (std::vector<int>{4, 9, 5, 7}));
  const auto e = by_child(g);
  EXPECT_EQ(e.at(9).relation, Relation::Right);
  EXPECT_EQ(e.at(5).parent_id, 4);  // equidistant from 4 and 9
  EXPECT_EQ(e.at(7).parent_id, 4);
  EXPECT_EQ(e.at(5).relation, Relation::Front);  // (0.1, -0.3): -71.6°, in the front sector
  EXPECT_EQ(e.at(7).relation, Relation::Behind);
}

TEST(SceneGraph, StackedObjectsHangUnderTheirSupportAndAreNeverTheRoot) {
  geometry::Layout l;
  // The mug sits on the plate at the centre: it hangs under the plate with `on`;
  // the fork then takes the mug as its nearest node.
  l.objects = {object(2, "plate", 0.0, 0.0), object(3, "mug", 0.03, 0.0, 2), object(4, "fork", 0.2, 0.0),
               object(5, "bowl", -0.3, 0.1)};
  const SceneGraph g = build_scene_graph(l, {SceneCentre::Support});
  EXPECT_EQ(g.nodes[0].object.id, 2);
  const auto e = by_child(g);
  EXPECT_EQ(e.at(3).parent_id, 2);
  EXPECT_EQ(e.at(3).relation, Relation::On);
  EXPECT_EQ(e.at(4).parent_id, 3);  // nearest node is the mug (0.17 m), not the plate
  EXPECT_EQ(e.at(4).relation, Relation::Right);

  geometry::Layout root_stacked;
  root_stacked.objects = {object(2, "mug", 0.0, 0.0, 3), object(3, "plate", 0.2, 0.0)};
  EXPECT_EQ(build_scene_graph(root_stacked).nodes[0].object.id, 3);
}

TEST(SceneGraph, BadLayoutsAreRejected) {
  geometry::Layout twice;
  twice.objects = {object(2, "mug", 0, 0), object(2, "cup", 0.1, 0)};
  EXPECT_THROW((void)build_scene_graph(twice), InputError);
  geometry::Layout missing;
  missing.objects = {object(2, "mug", 0, 0, 9)};
  EXPECT_THROW((void)build_scene_graph(missing), InputError);
  geometry::Layout cycle;
  cycle.objects = {object(2, "mug", 0, 0), object(3, "plate", 0.3, 0, 4), object(4, "bowl", 0.3, 0, 3)};
  EXPECT_THROW((void)build_scene_graph(cycle), InputError);
  EXPECT_TRUE(build_scene_graph(geometry::Layout{}).empty());
  EXPECT_TRUE(layout_from_graph(build_scene_graph(geometry::Layout{})).objects.empty());
}

TEST(SceneGraph, RandomLayoutsGiveATreeOverAllObjects) {
  const std::vector<std::string> cats{"mug", "plate", "bowl", "fork", "book", "pen"};
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const int n = 1 + static_cast<int>(seed % 30);
    const geometry::Layout l = test::random_layout(seed, n, cats);
    const SceneGraph g = build_scene_graph(l);
    ASSERT_EQ(g.size(), static_cast<std::size_t>(n));
    EXPECT_FALSE(check_scene_graph(g).has_value()) << *check_scene_graph(g);
    EXPECT_EQ(edges(g).size(), static_cast<std::size_t>(n - 1));
    // Everything reachable from the root.
    EXPECT_EQ(g.subtree(0).size(), static_cast<std::size_t>(n));
    for (const SceneNode& node : g.nodes) {
      if (node.parent < 0) continue;
      const SceneNode& p = g.nodes[static_cast<std::size_t>(node.parent)];
      EXPECT_TRUE((node.offset - (node.object.position - p.object.position)).norm() < 1e-15);
      if (node.object.on != 0) {
        EXPECT_EQ(node.relation, Relation::On);
        EXPECT_EQ(p.object.id, node.object.on);
      } else {
        EXPECT_EQ(node.relation, relation_of_offset(node.offset));
      }
    }
    // Eq. 6 order: each attached node was the nearest to the graph at its step (table-level ones).
    for (std::size_t k = 1; k < g.size(); ++k) {
      const auto& chosen = g.nodes[k];
      if (chosen.object.on != 0) continue;
      const double d = chosen.offset.norm();
      for (std::size_t j = 0; j < k; ++j) {
        EXPECT_GE((chosen.object.position - g.nodes[j].object.position).norm(), d - 1e-15);
      }
    }
    // Back to the layout: the same objects.
    geometry::Layout back = layout_from_graph(g);
    ASSERT_EQ(back.objects.size(), l.objects.size());
    for (std::size_t i = 0; i < l.objects.size(); ++i) {
      EXPECT_EQ(back.objects[i].id, l.objects[i].id);
      EXPECT_EQ(back.objects[i].category, l.objects[i].category);
      EXPECT_EQ(back.objects[i].on, l.objects[i].on);
      EXPECT_NEAR((back.objects[i].position - l.objects[i].position).norm(), 0.0, 1e-12);
      EXPECT_EQ(back.objects[i].yaw, l.objects[i].yaw);
      EXPECT_EQ(back.objects[i].seed, l.objects[i].seed);
    }
    EXPECT_EQ(back.support_id, 1);
  }
}

TEST(SceneGraph, IsDeterministicAndIndependentOfTheObjectOrder) {
  geometry::Layout l = test::random_layout(7, 25, {"mug", "cup", "bowl"});
  const SceneGraph a = build_scene_graph(l);
  std::reverse(l.objects.begin(), l.objects.end());
  const SceneGraph b = build_scene_graph(l);
  ASSERT_EQ(a.size(), b.size());
  const auto ea = edges(a);
  const auto eb = edges(b);
  for (std::size_t i = 0; i < ea.size(); ++i) {
    EXPECT_EQ(ea[i].parent_id, eb[i].parent_id);
    EXPECT_EQ(ea[i].child_id, eb[i].child_id);
    EXPECT_EQ(ea[i].relation, eb[i].relation);
    EXPECT_EQ(ea[i].offset, eb[i].offset);
  }
}

TEST(SceneGraph, LayoutFromAModifiedGraphFollowsTheOffsets) {
  SceneGraph g = build_scene_graph(desk());
  g.nodes[0].object.position += Eigen::Vector2d(0.1, -0.02);  // move the root: everything follows
  const int mug = g.find(4);
  g.nodes[static_cast<std::size_t>(mug)].offset = {0.0, 0.3};  // the mug straight behind now
  const geometry::Layout l = layout_from_graph(g);
  std::map<int, geometry::LayoutObject> o;
  for (const auto& x : l.objects) o[x.id] = x;
  EXPECT_NEAR((o[2].position - Eigen::Vector2d(0.1, -0.07)).norm(), 0, 1e-12);
  EXPECT_NEAR((o[4].position - Eigen::Vector2d(0.1, 0.23)).norm(), 0, 1e-12);
  EXPECT_NEAR((o[5].position - Eigen::Vector2d(-0.17, 0.31)).norm(), 0, 1e-12);  // monitor follows the mug
  EXPECT_EQ(o[8].on, 7);
  EXPECT_EQ(o[3].on, 0);

  SceneGraph broken = g;
  broken.nodes[2].parent = 5;  // a parent after its child
  EXPECT_THROW((void)layout_from_graph(broken), InputError);
  SceneGraph dup = g;
  dup.nodes[1].object.id = 2;
  EXPECT_THROW((void)layout_from_graph(dup), InputError);
}

}  // namespace
}  // namespace gopla::datagen
