// Mutation (GOPLA §III-C): with probability p_m per object, replace its
// category c_i by a category c_k of the table whose functional similarity
// s_f(c_i, c_k) exceeds tau_p (strictly), chosen uniformly among those that
// qualify (sorted by name) with the caller's Rng; resample its size uniformly
// per axis within the new category's size range (mutation_size_range); keep
// id, position, yaw, colour, seed and `on`.
//
// s_f is geometry::functional_similarity (WordNet Wu-Palmer over all
// hypernym paths, DESIGN §8) where the paper uses the cosine of CLIP text
// embeddings; the paper gives no value for tau_p, so the default is 0.7.
// Never into the same category; an object with no qualifying category is
// kept as it is. An object others rest on (`on`) only mutates into a
// category that `supports` objects.
//
// Draws, objects in ascending id order: one bernoulli(p_m) each; for an
// object that mutates and has candidates, one below(candidates) and three
// uniform() for the size (x, y, z). The same seed gives the same result.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "gopla/datagen/rng.hpp"
#include "gopla/datagen/scene_graph.hpp"
#include "gopla/geometry/categories.hpp"
#include "gopla/geometry/layout.hpp"
#include "gopla/geometry/procedural.hpp"

namespace gopla::datagen {

struct MutationOptions {
  double probability = 0.1;  // p_m per object (the paper gives no value)
  double tau_p = 0.7;        // s_f must exceed it (the paper gives no value)
  // Categories an object may become (the "mesh library"); empty: every
  // category of the table. Names must be in the table.
  std::vector<std::string> library;
};

struct MutationRecord {
  int id = 0;             // the object
  std::string from, to;   // categories (from as written in the layout, to the table's name)
  double similarity = 0;  // s_f(from, to) > tau_p
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // the resampled size (m)
};

struct MutationResult {
  geometry::Layout layout;
  std::vector<MutationRecord> mutations;  // in id order
};

// The categories `category` may mutate into: s_f > tau_p, not itself, in
// `library` when it is not empty, `supports` when required; sorted by name,
// with their similarity. Throws InputError for a category not in the table.
[[nodiscard]] std::vector<std::pair<std::string, double>> mutation_candidates(
    const geometry::CategoryTable& table, const std::string& category, double tau_p,
    const std::vector<std::string>& library = {}, bool must_support = false);

// The size range a mutated object of `category` is drawn from: the category
// table's size_min/size_max, intersected with geometry::procedural_size_range
// when the category is procedural (they differ for a few, e.g. a procedural
// mug is at least 0.10 m wide with its handle, the table says 0.08), so the
// size suits both; the table's alone on an axis where they do not overlap.
// Throws InputError for a category not in the table.
[[nodiscard]] geometry::SizeRange mutation_size_range(const geometry::CategoryTable& table,
                                                      const std::string& category);

// Mutates a copy of the layout. Throws InputError for an object whose
// category is not in the table, or a library name that is not.
[[nodiscard]] MutationResult mutate(const geometry::Layout& layout, const geometry::CategoryTable& table,
                                    Rng& rng, const MutationOptions& options = {});

// Mutates the graph's nodes in place (the same draws as mutate() of its layout).
std::vector<MutationRecord> mutate(SceneGraph& graph, const geometry::CategoryTable& table, Rng& rng,
                                   const MutationOptions& options = {});

}  // namespace gopla::datagen
