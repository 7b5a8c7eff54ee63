// Mutation: functionally similar categories above tau_p, sizes in range, seeded.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <set>

#include "fixtures.hpp"
#include "gopla/datagen/mutation.hpp"
#include "gopla/geometry/procedural.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::datagen {
namespace {

using geometry::functional_similarity;
using test::table;

bool in_range(const geometry::Category& c, const Eigen::Vector3d& size) {
  for (int a = 0; a < 3; ++a) {
    if (size[a] < c.size_min[a] - 1e-6 || size[a] > c.size_max[a] + 1e-6) return false;
  }
  return true;
}

MutationOptions with(double p_m, double tau_p = 0.7) {
  MutationOptions o;
  o.probability = p_m;
  o.tau_p = tau_p;
  return o;
}

geometry::Layout kitchen() {
  geometry::Layout l;
  l.objects = {test::object(2, "plate", 0, 0),      test::object(3, "mug", 0.02, 0.01, 2),
               test::object(4, "bowl", 0.3, 0.1),   test::object(5, "fork", -0.2, 0),
               test::object(6, "bottle", 0.1, 0.3), test::object(7, "cup", -0.3, 0.2)};
  return l;
}

TEST(Mutation, CandidatesOfAMugAreAboveTauP) {
  const MutationOptions defaults;
  EXPECT_DOUBLE_EQ(defaults.tau_p, 0.7);
  const auto c = mutation_candidates(table(), "mug", defaults.tau_p);
  std::cout << "[ mug ] " << c.size() << " of " << table().size() - 1
            << " categories qualify at tau_p = " << defaults.tau_p << ":";
  for (const auto& [name, s] : c) std::cout << " " << name << " (" << s << ")";
  std::cout << "\n";
  ASSERT_FALSE(c.empty());
  bool has_cup = false;
  for (std::size_t i = 0; i < c.size(); ++i) {
    EXPECT_NE(c[i].first, "mug");
    EXPECT_GT(functional_similarity(table(), "mug", c[i].first), 0.7) << c[i].first;
    EXPECT_DOUBLE_EQ(c[i].second, functional_similarity(table(), "mug", c[i].first));
    if (i > 0) {
      EXPECT_LT(c[i - 1].first, c[i].first);  // sorted by name
    }
    has_cup = has_cup || c[i].first == "cup";
  }
  EXPECT_TRUE(has_cup);
  // Everything above tau_p is there, nothing at or below it.
  std::size_t above = 0;
  for (const auto& name : table().names()) {
    if (name != "mug" && functional_similarity(table(), "mug", name) > 0.7) ++above;
  }
  EXPECT_EQ(above, c.size());
  // The library restricts, `supports` filters; aliases resolve.
  EXPECT_EQ(mutation_candidates(table(), "mug", 0.7, {"cup", "keyboard"}).size(), 1u);
  for (const auto& [name, s] : mutation_candidates(table(), "plate", 0.5, {}, true)) {
    EXPECT_TRUE(table().find(name)->supports) << name;
  }
  EXPECT_EQ(mutation_candidates(table(), "coffee mug", 0.7).size(), c.size());
  EXPECT_TRUE(mutation_candidates(table(), "mug", 1.0).empty());
}

TEST(Mutation, ReplacesOnlyWithCategoriesAboveTauPAndResamplesTheSize) {
  const geometry::Layout before = kitchen();
  int mutated = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    Rng rng(seed);
    const MutationResult r = mutate(before, table(), rng, with(1.0, 0.7));
    ASSERT_EQ(r.layout.objects.size(), before.objects.size());
    std::map<int, const MutationRecord*> rec;
    for (const auto& m : r.mutations) rec[m.id] = &m;
    for (std::size_t i = 0; i < before.objects.size(); ++i) {
      const auto& o = before.objects[i];
      const auto& n = r.layout.objects[i];
      EXPECT_EQ(n.id, o.id);
      EXPECT_EQ(n.position, o.position);
      EXPECT_EQ(n.yaw, o.yaw);
      EXPECT_EQ(n.on, o.on);
      EXPECT_EQ(n.seed, o.seed);
      const bool any = !mutation_candidates(table(), o.category, 0.7, {}, o.id == 2).empty();
      ASSERT_EQ(rec.count(o.id) == 1, any) << o.category;  // p_m = 1: every object with a candidate
      if (!any) {
        EXPECT_EQ(n.category, o.category);
        continue;
      }
      ++mutated;
      EXPECT_NE(n.category, o.category);
      EXPECT_GT(functional_similarity(table(), o.category, n.category), 0.7)
          << o.category << " -> " << n.category;
      ASSERT_TRUE(n.size.has_value());
      EXPECT_TRUE(in_range(*table().find(n.category), *n.size)) << n.category << " " << n.size->transpose();
      EXPECT_TRUE(mutation_size_range(table(), n.category).contains(n.size->cast<float>(), 1e-6f));
      if (geometry::is_procedural_category(n.category)) {
        EXPECT_TRUE(geometry::procedural_size_range(n.category).contains(n.size->cast<float>(), 1e-4f))
            << n.category;
      }
      EXPECT_EQ(rec[o.id]->from, o.category);
      EXPECT_EQ(rec[o.id]->to, n.category);
      EXPECT_EQ(rec[o.id]->size, *n.size);
    }
    // The plate carries the mug: it only becomes a category that supports objects.
    EXPECT_TRUE(table().find(r.layout.objects[0].category)->supports) << r.layout.objects[0].category;
  }
  EXPECT_GT(mutated, 30);
}

TEST(Mutation, SizeRangeIsTheTablesWithinTheProceduralOne) {
  const auto mug = mutation_size_range(table(), "mug");  // procedural mugs are >= 0.10 m wide (handle)
  EXPECT_FLOAT_EQ(mug.min.x(), 0.10f);
  EXPECT_FLOAT_EQ(mug.max.x(), 0.13f);
  EXPECT_FLOAT_EQ(mug.min.z(), 0.08f);
  const auto bottle = mutation_size_range(table(), "bottle");
  EXPECT_EQ(bottle.min, table().find("bottle")->size_min);
  EXPECT_EQ(bottle.max, table().find("bottle")->size_max);
}

TEST(Mutation, SameSeedSameResultDifferentSeedsDiffer) {
  const geometry::Layout l = kitchen();
  Rng a(123), b(123);
  const MutationResult x = mutate(l, table(), a, with(0.5));
  const MutationResult y = mutate(l, table(), b, with(0.5));
  ASSERT_EQ(x.mutations.size(), y.mutations.size());
  for (std::size_t i = 0; i < x.mutations.size(); ++i) {
    EXPECT_EQ(x.mutations[i].id, y.mutations[i].id);
    EXPECT_EQ(x.mutations[i].to, y.mutations[i].to);
    EXPECT_EQ(x.mutations[i].size, y.mutations[i].size);
  }
  std::set<std::string> outcomes;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Rng r(seed);
    std::string key;
    for (const auto& o : mutate(l, table(), r, with(0.5)).layout.objects) key += o.category + ",";
    outcomes.insert(key);
  }
  EXPECT_GT(outcomes.size(), 5u);
  // The object order of the layout does not matter (ids are).
  geometry::Layout reversed = l;
  std::reverse(reversed.objects.begin(), reversed.objects.end());
  Rng c(123);
  const MutationResult z = mutate(reversed, table(), c, with(0.5));
  ASSERT_EQ(z.mutations.size(), x.mutations.size());
  for (std::size_t i = 0; i < x.mutations.size(); ++i) EXPECT_EQ(z.mutations[i].to, x.mutations[i].to);
}

TEST(Mutation, ZeroProbabilityOrNoCandidateKeepsTheLayout) {
  const geometry::Layout l = kitchen();
  Rng rng(7);
  const MutationResult r = mutate(l, table(), rng, with(0.0));
  EXPECT_TRUE(r.mutations.empty());
  ASSERT_EQ(r.layout.objects.size(), l.objects.size());
  for (std::size_t i = 0; i < l.objects.size(); ++i) {
    EXPECT_EQ(r.layout.objects[i].category, l.objects[i].category);
    EXPECT_EQ(r.layout.objects[i].size.has_value(), l.objects[i].size.has_value());
    EXPECT_EQ(r.layout.objects[i].position, l.objects[i].position);
  }
  Rng rng2(7);
  EXPECT_TRUE(mutate(l, table(), rng2, with(1.0, 1.0)).mutations.empty());  // s_f > 1: nothing qualifies
}

TEST(Mutation, GraphOverloadMatchesTheLayoutOne) {
  const geometry::Layout l = kitchen();
  SceneGraph g = build_scene_graph(l);
  Rng a(42), b(42);
  const auto records = mutate(g, table(), a, with(0.6));
  const MutationResult r = mutate(l, table(), b, with(0.6));
  ASSERT_EQ(records.size(), r.mutations.size());
  for (std::size_t i = 0; i < records.size(); ++i) {
    EXPECT_EQ(records[i].id, r.mutations[i].id);
    EXPECT_EQ(records[i].to, r.mutations[i].to);
    EXPECT_EQ(records[i].size, r.mutations[i].size);
  }
  const geometry::Layout back = layout_from_graph(g);
  for (std::size_t i = 0; i < back.objects.size(); ++i) {
    EXPECT_EQ(back.objects[i].category, r.layout.objects[i].category);
  }
}

TEST(Mutation, UnknownCategoriesAreInputErrors) {
  geometry::Layout l;
  l.objects = {test::object(2, "teapot of doom", 0, 0)};
  Rng rng(1);
  EXPECT_THROW((void)mutate(l, table(), rng), InputError);
  EXPECT_THROW((void)mutate(kitchen(), table(), rng,
                            [] {
                              MutationOptions o = with(1.0);
                              o.library = {"flux capacitor"};
                              return o;
                            }()),
               InputError);
  EXPECT_THROW((void)mutation_candidates(table(), "teapot of doom", 0.7), InputError);
}

}  // namespace
}  // namespace gopla::datagen
