// Crossover: category-matched subtrees swap between two scene graphs.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "fixtures.hpp"
#include "gopla/datagen/crossover.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::datagen {
namespace {

std::multiset<std::string> categories(const SceneGraph& g) {
  std::multiset<std::string> out;
  for (const auto& n : g.nodes) out.insert(n.object.category);
  return out;
}

CrossoverOptions coin(double p_c) {
  CrossoverOptions o;
  o.probability = p_c;
  return o;
}

// The categories of two graphs together.
std::multiset<std::string> pair_categories(const SceneGraph& x, const SceneGraph& y) {
  std::multiset<std::string> out = categories(x);
  for (const auto& c : categories(y)) out.insert(c);
  return out;
}

bool unique_ids(const SceneGraph& g) {
  std::set<int> ids;
  for (const auto& n : g.nodes) {
    if (!ids.insert(n.object.id).second || n.object.id < 1 || n.object.id > 65534) return false;
  }
  return true;
}

void expect_consistent(const SceneGraph& g) {
  EXPECT_FALSE(check_scene_graph(g).has_value()) << *check_scene_graph(g);
  EXPECT_TRUE(unique_ids(g));
  EXPECT_EQ(g.subtree(0).size(), g.size());
  for (const auto& n : g.nodes) {
    if (n.parent < 0) continue;
    const auto& p = g.nodes[static_cast<std::size_t>(n.parent)];
    EXPECT_NEAR((n.object.position - p.object.position - n.offset).norm(), 0.0, 1e-12);
  }
  (void)layout_from_graph(g);  // does not throw
}

TEST(Crossover, SwapsTheMatchedSubtreesKeepingOffsetsAndCounts) {
  const SceneGraph a = build_scene_graph(test::desk());
  const SceneGraph b = build_scene_graph(test::other_desk());
  const auto pairs = matching_edges(a, b);
  ASSERT_EQ(pairs.size(), 1u);  // keyboard -> mouse is the only edge both have
  Rng rng(3);
  const CrossoverResult r = crossover(a, b, rng, coin(1.0));
  ASSERT_TRUE(r.swap.has_value());
  EXPECT_EQ(r.candidates, 1u);
  EXPECT_EQ(r.swap->parent_category, "keyboard");
  EXPECT_EQ(r.swap->child_category, "mouse");
  EXPECT_EQ(r.swap->moved_from_first, (std::vector<int>{3}));
  EXPECT_EQ(r.swap->moved_from_second, (std::vector<int>{2, 3, 4}));  // mouse, mug, spoon
  // Counts: the first child loses 1 and gains 3; the pair keeps every object.
  EXPECT_EQ(r.first.size(), 9u);
  EXPECT_EQ(r.second.size(), 4u);
  EXPECT_EQ(pair_categories(a, b), pair_categories(r.first, r.second));
  expect_consistent(r.first);
  expect_consistent(r.second);
  // Renumbering: kept ids stay, received ones continue from the largest kept id.
  EXPECT_EQ(r.swap->renumbered_first, (std::vector<std::pair<int, int>>{{2, 9}, {3, 10}, {4, 11}}));
  EXPECT_EQ(r.swap->renumbered_second, (std::vector<std::pair<int, int>>{{3, 7}}));
  // The moved subtree keeps its offsets along every edge and hangs under the first graph's keyboard.
  const auto& first = r.first;
  const int mouse = first.find(9), mug = first.find(10), spoon = first.find(11);
  ASSERT_GE(mouse, 0);
  ASSERT_GE(mug, 0);
  ASSERT_GE(spoon, 0);
  const auto node = [&](const SceneGraph& g, int i) { return g.nodes[static_cast<std::size_t>(i)]; };
  EXPECT_EQ(node(first, node(first, mouse).parent).object.id, 2);  // the keyboard of the first desk
  EXPECT_EQ(node(first, node(first, mug).parent).object.id, 9);
  EXPECT_EQ(node(first, node(first, spoon).parent).object.id, 10);
  for (const int id : {2, 3, 4}) {
    const auto& src = node(b, b.find(id));
    const auto& dst = node(first, first.find(id + 7));
    EXPECT_EQ(src.offset, dst.offset) << id;
    EXPECT_EQ(src.relation, dst.relation) << id;
    EXPECT_EQ(src.object.category, dst.object.category);
    EXPECT_EQ(src.object.yaw, dst.object.yaw);
  }
  // Absolute positions re-expressed from the new parent: keyboard (0, -0.05) + (0.25, 0.02).
  EXPECT_NEAR((node(first, mouse).object.position - Eigen::Vector2d(0.25, -0.03)).norm(), 0, 1e-12);
  // The first desk's nodes outside the swap are untouched.
  for (const int id : {2, 4, 5, 6, 7, 8}) {
    EXPECT_EQ(node(first, first.find(id)).object.position, node(a, a.find(id)).object.position);
  }
  // The mouse keeps its place among the keyboard's children.
  const auto& kids = node(first, 0).children;
  ASSERT_EQ(kids.size(), 2u);
  EXPECT_EQ(node(first, kids[0]).object.id, 4);
  EXPECT_EQ(node(first, kids[1]).object.id, 9);
  // The other way: the desk's mouse under the other desk's keyboard at offset (0.28, 0).
  const auto& second = r.second;
  const auto& moved = node(second, second.find(7));
  EXPECT_EQ(moved.offset, Eigen::Vector2d(0.28, 0.0));
  EXPECT_NEAR((moved.object.position - Eigen::Vector2d(0.33, 0.0)).norm(), 0, 1e-12);
}

TEST(Crossover, KeepReceivingOffsetPutsTheNewSubtreeWhereTheOldOneWas) {
  const SceneGraph a = build_scene_graph(test::desk());
  const SceneGraph b = build_scene_graph(test::other_desk());
  const CrossoverResult r = swap_subtrees(a, b, matching_edges(a, b).at(0), true);
  const auto& mouse = r.first.nodes[static_cast<std::size_t>(r.first.find(9))];
  EXPECT_EQ(mouse.offset, Eigen::Vector2d(0.28, 0.0));
  EXPECT_NEAR((mouse.object.position - Eigen::Vector2d(0.28, -0.05)).norm(), 0, 1e-12);
  // Below the connecting edge the offsets are the donor's.
  const auto& mug = r.first.nodes[static_cast<std::size_t>(r.first.find(10))];
  EXPECT_EQ(mug.offset, b.nodes[static_cast<std::size_t>(b.find(3))].offset);
}

TEST(Crossover, NoOpWhenNoEdgeMatches) {
  geometry::Layout l;
  l.objects = {test::object(2, "lamp", 0, 0), test::object(3, "vase", 0.2, 0)};
  const SceneGraph a = build_scene_graph(test::desk());
  const SceneGraph b = build_scene_graph(l);
  EXPECT_TRUE(matching_edges(a, b).empty());
  Rng rng(11), fresh(11);
  const CrossoverResult r = crossover(a, b, rng, coin(1.0));
  EXPECT_FALSE(r.swap.has_value());
  EXPECT_EQ(r.candidates, 0u);
  EXPECT_EQ(r.first.size(), a.size());
  EXPECT_EQ(r.second.size(), b.size());
  EXPECT_EQ(rng.next(), fresh.next());  // no draw was taken
  // Matching parent but not child (or child but not parent) is no match: keyboard -> mug
  // against the other desk's keyboard -> mouse and mouse -> mug.
  geometry::Layout c;
  c.objects = {test::object(2, "keyboard", 0, 0), test::object(3, "mug", 0.3, 0)};
  EXPECT_TRUE(matching_edges(build_scene_graph(c), build_scene_graph(test::other_desk())).empty());
}

TEST(Crossover, NoOpWhenTheCoinSaysNo) {
  const SceneGraph a = build_scene_graph(test::desk());
  const SceneGraph b = build_scene_graph(test::other_desk());
  Rng rng(5);
  const CrossoverResult r = crossover(a, b, rng, coin(0.0));
  EXPECT_FALSE(r.swap.has_value());
  EXPECT_EQ(r.candidates, 1u);
  const auto ea = edges(a), er = edges(r.first);
  ASSERT_EQ(ea.size(), er.size());
  for (std::size_t i = 0; i < ea.size(); ++i) {
    EXPECT_EQ(ea[i].child_id, er[i].child_id);
    EXPECT_EQ(ea[i].offset, er[i].offset);
  }
  // About p_c of the calls swap.
  int swaps = 0;
  Rng flips(99);
  for (int i = 0; i < 1000; ++i) swaps += crossover(a, b, flips, coin(0.3)).swap.has_value() ? 1 : 0;
  EXPECT_NEAR(swaps / 1000.0, 0.3, 0.05);
}

TEST(Crossover, RandomGraphsKeepTheInvariants) {
  const std::vector<std::string> cats{"mug", "plate", "bowl", "fork"};
  int swapped = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const SceneGraph a = build_scene_graph(test::random_layout(seed, 3 + static_cast<int>(seed % 15), cats));
    const SceneGraph b =
        build_scene_graph(test::random_layout(seed + 1000, 2 + static_cast<int>(seed % 11), cats));
    Rng rng(seed);
    const CrossoverResult r = crossover(a, b, rng, coin(1.0));
    EXPECT_EQ(r.first.size() + r.second.size(), a.size() + b.size());
    EXPECT_EQ(pair_categories(a, b), pair_categories(r.first, r.second));
    expect_consistent(r.first);
    expect_consistent(r.second);
    for (const auto& p : matching_edges(a, b)) {
      const auto& x = a.nodes[static_cast<std::size_t>(p.first_child)];
      const auto& y = b.nodes[static_cast<std::size_t>(p.second_child)];
      EXPECT_EQ(x.object.category, y.object.category);
      EXPECT_EQ(a.nodes[static_cast<std::size_t>(x.parent)].object.category,
                b.nodes[static_cast<std::size_t>(y.parent)].object.category);
    }
    if (!r.swap) continue;
    ++swapped;
    // The connecting edge of each child joins the matched categories, and every moved
    // node keeps its offset and relation.
    const auto check_moved = [&](const SceneGraph& child, const SceneGraph& donor,
                                 const std::vector<std::pair<int, int>>& renumbered) {
      for (const auto& [old_id, new_id] : renumbered) {
        const auto& src = donor.nodes[static_cast<std::size_t>(donor.find(old_id))];
        const auto& dst = child.nodes[static_cast<std::size_t>(child.find(new_id))];
        EXPECT_EQ(src.offset, dst.offset);
        EXPECT_EQ(src.relation, dst.relation);
        EXPECT_EQ(src.object.category, dst.object.category);
      }
      const auto& top = child.nodes[static_cast<std::size_t>(child.find(renumbered.front().second))];
      EXPECT_EQ(top.object.category, r.swap->child_category);
      EXPECT_EQ(child.nodes[static_cast<std::size_t>(top.parent)].object.category, r.swap->parent_category);
    };
    check_moved(r.first, b, r.swap->renumbered_first);
    check_moved(r.second, a, r.swap->renumbered_second);
    // Stacked objects moved with an `on` edge stay on their (new) parent in the layout.
    for (const auto& o : layout_from_graph(r.first).objects) {
      if (o.on == 0) continue;
      const auto& n = r.first.nodes[static_cast<std::size_t>(r.first.find(o.id))];
      EXPECT_EQ(r.first.nodes[static_cast<std::size_t>(n.parent)].object.id, o.on);
    }
  }
  EXPECT_GT(swapped, 30);
}

TEST(Crossover, SameSeedSameChildren) {
  const std::vector<std::string> cats{"mug", "plate", "bowl"};
  const SceneGraph a = build_scene_graph(test::random_layout(21, 14, cats));
  const SceneGraph b = build_scene_graph(test::random_layout(22, 12, cats));
  ASSERT_GT(matching_edges(a, b).size(), 1u);
  Rng r1(77), r2(77);
  const CrossoverResult x = crossover(a, b, r1, coin(1.0));
  const CrossoverResult y = crossover(a, b, r2, coin(1.0));
  ASSERT_TRUE(x.swap && y.swap);
  EXPECT_EQ(x.swap->first_edge.child_id, y.swap->first_edge.child_id);
  EXPECT_EQ(x.swap->second_edge.child_id, y.swap->second_edge.child_id);
  const auto lx = layout_from_graph(x.first), ly = layout_from_graph(y.first);
  ASSERT_EQ(lx.objects.size(), ly.objects.size());
  for (std::size_t i = 0; i < lx.objects.size(); ++i) {
    EXPECT_EQ(lx.objects[i].id, ly.objects[i].id);
    EXPECT_EQ(lx.objects[i].position, ly.objects[i].position);
  }
}

TEST(Crossover, RejectsBadPairs) {
  const SceneGraph a = build_scene_graph(test::desk());
  const SceneGraph b = build_scene_graph(test::other_desk());
  EXPECT_THROW((void)swap_subtrees(a, b, {0, 1}), InputError);  // a root is no edge
  EXPECT_THROW((void)swap_subtrees(a, b, {1, 99}), InputError);
}

}  // namespace
}  // namespace gopla::datagen
