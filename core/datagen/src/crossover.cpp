// Crossover: swapping category-matched subtrees of two scene graphs.
#include "gopla/datagen/crossover.hpp"

#include <algorithm>
#include <map>

#include "gopla/kernel/error.hpp"

namespace gopla::datagen {
namespace {

constexpr int kMaxId = 65534;

const SceneNode& at(const SceneGraph& g, int i) {
  return g.nodes[static_cast<std::size_t>(i)];
}

SceneEdge edge_of(const SceneGraph& g, int child) {
  const SceneNode& c = at(g, child);
  return {at(g, c.parent).object.id, c.object.id, c.relation, c.offset};
}

// `receiver` with the subtree below `cut` (a non-root node index) replaced by
// the subtree of `donor` below `graft`. Ids of received nodes are renumbered.
SceneGraph transplant(const SceneGraph& receiver, int cut, const SceneGraph& donor, int graft,
                      bool keep_receiving_offset, std::vector<std::pair<int, int>>& renumbered) {
  const std::vector<int> removed = receiver.subtree(cut);
  std::vector<bool> gone(receiver.nodes.size(), false);
  for (int r : removed) gone[static_cast<std::size_t>(r)] = true;

  SceneGraph out;
  out.frame = receiver.frame;
  out.centre = receiver.centre;
  // Kept nodes, in their order (parents still come first).
  std::vector<int> new_index(receiver.nodes.size(), -1);
  int max_id = 0;
  for (std::size_t i = 0; i < receiver.nodes.size(); ++i) {
    if (gone[i]) continue;
    new_index[i] = static_cast<int>(out.nodes.size());
    out.nodes.push_back(receiver.nodes[i]);
    max_id = std::max(max_id, receiver.nodes[i].object.id);
  }
  const int attach = new_index[static_cast<std::size_t>(at(receiver, cut).parent)];
  const int first_new = static_cast<int>(out.nodes.size());
  for (SceneNode& node : out.nodes) {
    std::vector<int> kids;
    for (int c : node.children) {
      if (c == cut) {
        kids.push_back(first_new);  // the graft takes the cut subtree's place among its siblings
      } else if (!gone[static_cast<std::size_t>(c)]) {
        kids.push_back(new_index[static_cast<std::size_t>(c)]);
      }
    }
    node.children = std::move(kids);
    if (node.parent >= 0) node.parent = new_index[static_cast<std::size_t>(node.parent)];
  }

  // Received nodes, in the donor subtree's preorder: parents before children.
  const std::vector<int> moved = donor.subtree(graft);
  std::map<int, int> donor_to_new;
  for (std::size_t k = 0; k < moved.size(); ++k) donor_to_new[moved[k]] = first_new + static_cast<int>(k);
  if (max_id + static_cast<int>(moved.size()) > kMaxId) {
    throw InputError("crossover: renumbering would pass object id " + std::to_string(kMaxId));
  }
  for (std::size_t k = 0; k < moved.size(); ++k) {
    SceneNode node = at(donor, moved[k]);
    const int new_id = max_id + 1 + static_cast<int>(k);
    renumbered.emplace_back(node.object.id, new_id);
    node.object.id = new_id;
    if (k == 0) {
      node.parent = attach;
      if (keep_receiving_offset) {
        node.offset = at(receiver, cut).offset;
        node.relation = at(receiver, cut).relation;
      }
    } else {
      node.parent = donor_to_new.at(node.parent);
    }
    for (int& c : node.children) c = donor_to_new.at(c);
    out.nodes.push_back(std::move(node));
  }
  // Re-express the received nodes from their new parent (parents first); the
  // kept ones keep their positions bit for bit.
  for (std::size_t i = static_cast<std::size_t>(first_new); i < out.nodes.size(); ++i) {
    SceneNode& node = out.nodes[i];
    node.object.position = out.nodes[static_cast<std::size_t>(node.parent)].object.position + node.offset;
  }
  return out;
}

void check(const SceneGraph& g, const char* which) {
  if (auto problem = check_scene_graph(g))
    throw InputError(std::string("crossover: the ") + which + " graph: " + *problem);
}

}  // namespace

std::vector<EdgePair> matching_edges(const SceneGraph& first, const SceneGraph& second) {
  std::vector<EdgePair> out;
  for (std::size_t i = 1; i < first.nodes.size(); ++i) {
    const SceneNode& a = first.nodes[i];
    if (a.parent < 0) continue;
    const std::string& pa = at(first, a.parent).object.category;
    for (std::size_t j = 1; j < second.nodes.size(); ++j) {
      const SceneNode& b = second.nodes[j];
      if (b.parent < 0) continue;
      if (a.object.category == b.object.category && pa == at(second, b.parent).object.category) {
        out.push_back({static_cast<int>(i), static_cast<int>(j)});
      }
    }
  }
  return out;
}

CrossoverResult swap_subtrees(const SceneGraph& first, const SceneGraph& second, EdgePair pair,
                              bool keep_receiving_offset) {
  check(first, "first");
  check(second, "second");
  const auto valid = [](const SceneGraph& g, int i) { return i > 0 && i < static_cast<int>(g.nodes.size()); };
  if (!valid(first, pair.first_child) || !valid(second, pair.second_child)) {
    throw InputError("crossover: the edge pair names a root or a node that is not there");
  }
  CrossoverResult result;
  CrossoverSwap swap;
  swap.first_edge = edge_of(first, pair.first_child);
  swap.second_edge = edge_of(second, pair.second_child);
  swap.parent_category = at(first, at(first, pair.first_child).parent).object.category;
  swap.child_category = at(first, pair.first_child).object.category;
  for (int i : first.subtree(pair.first_child)) swap.moved_from_first.push_back(at(first, i).object.id);
  for (int i : second.subtree(pair.second_child)) swap.moved_from_second.push_back(at(second, i).object.id);
  result.first = transplant(first, pair.first_child, second, pair.second_child, keep_receiving_offset,
                            swap.renumbered_first);
  result.second = transplant(second, pair.second_child, first, pair.first_child, keep_receiving_offset,
                             swap.renumbered_second);
  result.candidates = 1;
  result.swap = std::move(swap);
  return result;
}

CrossoverResult crossover(const SceneGraph& first, const SceneGraph& second, Rng& rng,
                          const CrossoverOptions& options) {
  check(first, "first");
  check(second, "second");
  const std::vector<EdgePair> pairs = matching_edges(first, second);
  if (pairs.empty() || !rng.bernoulli(options.probability)) {
    CrossoverResult result;
    result.first = first;
    result.second = second;
    result.candidates = pairs.size();
    return result;
  }
  const auto k = static_cast<std::size_t>(rng.below(pairs.size()));
  CrossoverResult result = swap_subtrees(first, second, pairs[k], options.keep_receiving_offset);
  result.candidates = pairs.size();
  return result;
}

}  // namespace gopla::datagen
