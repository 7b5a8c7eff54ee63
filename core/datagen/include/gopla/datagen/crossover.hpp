// Crossover of two scene graphs (GOPLA §III-C): an edge e_i = (v_i, v_j) of
// the first graph and e_m = (v_m, v_n) of the second whose end categories
// match (c_i = c_m, the parents', and c_j = c_n, the children's) swap the
// subtrees below them -- v_j with its descendants goes to v_i's place under
// v_m in the second graph, v_n with its descendants under v_i in the first --
// with probability p_c.
//
// The moved subtrees keep every relative offset along their edges, the
// connecting one included (the offset of v_n from v_m is now its offset from
// v_i), so they keep their relations too; their absolute positions are
// re-expressed from the new parent (reposition()). Offsets and relations are
// in the table frame (scene_graph.hpp). With keep_receiving_offset the
// connecting edge takes the offset and relation of the edge it replaces
// instead (the new subtree root sits where the old one was).
//
// Ids: each child keeps the ids of the nodes it keeps; the nodes it receives
// are renumbered, in the moved subtree's preorder, from one past the largest
// kept id (so ids stay unique; `renumbered` lists the mapping). Categories are
// compared as exact strings.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gopla/datagen/rng.hpp"
#include "gopla/datagen/scene_graph.hpp"

namespace gopla::datagen {

struct CrossoverOptions {
  // p_c: the paper gives no value; 0.5 is this project's default.
  double probability = 0.5;
  bool keep_receiving_offset = false;
};

// A matching pair of edges, each named by its child's node index.
struct EdgePair {
  int first_child = -1;   // node index in the first graph
  int second_child = -1;  // node index in the second graph
};

struct CrossoverSwap {
  std::string parent_category, child_category;
  SceneEdge first_edge;                // the chosen edge of the first input (its ids)
  SceneEdge second_edge;               // of the second input
  std::vector<int> moved_from_first;   // ids, in the first input, of the subtree given to the second child
  std::vector<int> moved_from_second;  // ids, in the second input, of the subtree given to the first child
  std::vector<std::pair<int, int>> renumbered_first;   // (id in the second input, id in the first child)
  std::vector<std::pair<int, int>> renumbered_second;  // (id in the first input, id in the second child)
};

struct CrossoverResult {
  SceneGraph first, second;           // the children (copies of the inputs when nothing was swapped)
  std::size_t candidates = 0;         // matching edge pairs found
  std::optional<CrossoverSwap> swap;  // empty: no pair matched, or the coin said no
};

// Every pair of category-matched edges, ordered by (first child index, second
// child index).
[[nodiscard]] std::vector<EdgePair> matching_edges(const SceneGraph& first, const SceneGraph& second);

// Draws: none when no pair matches; else one bernoulli(p_c), then, when it
// says yes, one below(candidates) for the pair. Throws InputError when an
// input is malformed (check_scene_graph) or the renumbering would pass 65534.
[[nodiscard]] CrossoverResult crossover(const SceneGraph& first, const SceneGraph& second, Rng& rng,
                                        const CrossoverOptions& options = {});

// The swap itself, for a chosen pair (no draws).
[[nodiscard]] CrossoverResult swap_subtrees(const SceneGraph& first, const SceneGraph& second, EdgePair pair,
                                            bool keep_receiving_offset = false);

}  // namespace gopla::datagen
