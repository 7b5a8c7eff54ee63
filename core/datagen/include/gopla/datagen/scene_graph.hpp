// The scene graph of a table-top layout (GOPLA §III-C, eqs. 5-6): nodes are
// the layout's objects; the root is the object nearest the scene centre; then,
// repeatedly, the unassigned object nearest to the graph (its least distance
// to any node) is attached to its nearest node, until every object is in.
//
// Frames (DESIGN §6): positions, offsets and relations are all in the TABLE
// (support) frame -- x to the viewer's right, y away from the viewer -- not in
// the parent's frame: a child's relation is what a placement instruction
// would say ("the mouse is right of the keyboard"), independent of the
// parent's yaw, and it stays true when a subtree is moved to another parent
// (crossover.hpp) because the offsets travel unchanged.
//
// Distances are planar (x, y) between object centres. Ties: the candidate
// with the smaller object id is attached first, to the nearest node with the
// smaller id; the root likewise. Stacked objects (`on` = k != 0) are always
// attached to object k, with relation `on`, and become candidates once k is
// in the graph; they are never the root. Other objects may take a stacked
// object as their parent when it is the nearest node.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gopla/geometry/layout.hpp"
#include "gopla/types/relation.hpp"

namespace gopla::datagen {

struct SceneNode {
  geometry::LayoutObject object;     // position: table frame (recomputed by reposition())
  int parent = -1;                   // index into SceneGraph::nodes; -1 for the root
  Relation relation = Relation::On;  // of this node relative to its parent (unused for the root)
  // This node's position minus its parent's, table frame (m); zero for the root.
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();
  std::vector<int> children;  // indices into SceneGraph::nodes, in attachment order
};

struct SceneGraph {
  geometry::Layout frame;        // the layout without its objects: support, camera, source
  std::vector<SceneNode> nodes;  // nodes[0] is the root; every parent comes before its children
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // p_scene the root was chosen by

  [[nodiscard]] bool empty() const { return nodes.empty(); }
  [[nodiscard]] std::size_t size() const { return nodes.size(); }
  // Index of the node of object `id`; -1 when absent.
  [[nodiscard]] int find(int id) const;
  // The node and all its descendants, preorder (children in their order).
  [[nodiscard]] std::vector<int> subtree(int node) const;
};

// One edge, named by object ids: the child relative to the parent.
struct SceneEdge {
  int parent_id = 0;
  int child_id = 0;
  Relation relation = Relation::On;
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();  // child − parent, table frame
};

// The graph's edges, one per non-root node, in node order.
[[nodiscard]] std::vector<SceneEdge> edges(const SceneGraph& graph);

// p_scene of eq. 5.
enum class SceneCentre {
  Objects,  // the mean of the objects' centres (the scene's geometric centre; default)
  Support,  // the centre of the table top (the origin)
};

struct SceneGraphOptions {
  SceneCentre centre = SceneCentre::Objects;
};

// The relation of an offset (child − parent, table frame): the 45° sector of
// its direction (gopla::relation_for_angle); a zero offset reads as `right`
// (angle 0). Stacked objects get `on` instead (not decided here).
[[nodiscard]] Relation relation_of_offset(const Eigen::Vector2d& offset);

// Builds the graph. An empty layout gives an empty graph. Throws InputError
// for an object id used twice, an `on` id not in the layout, or `on` cycles.
[[nodiscard]] SceneGraph build_scene_graph(const geometry::Layout& layout,
                                           const SceneGraphOptions& options = {});

// Recomputes every non-root node's position from the root's position and the
// offsets along the edges (parents first); the root keeps its position.
void reposition(SceneGraph& graph);

// The layout of a (possibly modified) graph: `frame` with one object per node,
// sorted by id; positions from the root along the offsets (reposition());
// `on` = the parent's id for nodes whose relation is `on`, else 0; support_id
// 1, or one past the largest id when 1 is taken (as read_layout does). Throws
// InputError for duplicate ids or a malformed tree (bad parent indices, a
// parent after its child, children lists that disagree with the parents).
[[nodiscard]] geometry::Layout layout_from_graph(const SceneGraph& graph);

// Checks the tree invariants layout_from_graph relies on; the message of the
// first violation, or nothing.
[[nodiscard]] std::optional<std::string> check_scene_graph(const SceneGraph& graph);

}  // namespace gopla::datagen
