// Scene graphs of layouts (eqs. 5-6) and back.
#include "gopla/datagen/scene_graph.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>

#include "gopla/kernel/error.hpp"

namespace gopla::datagen {
namespace {

double distance2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double dx = a.x() - b.x();
  const double dy = a.y() - b.y();
  return dx * dx + dy * dy;
}

}  // namespace

int SceneGraph::find(int id) const {
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (nodes[i].object.id == id) return static_cast<int>(i);
  }
  return -1;
}

std::vector<int> SceneGraph::subtree(int node) const {
  std::vector<int> out;
  if (node < 0 || node >= static_cast<int>(nodes.size())) return out;
  std::vector<int> stack{node};
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    out.push_back(n);
    const auto& children = nodes[static_cast<std::size_t>(n)].children;
    for (auto it = children.rbegin(); it != children.rend(); ++it) stack.push_back(*it);
  }
  return out;
}

std::vector<SceneEdge> edges(const SceneGraph& graph) {
  std::vector<SceneEdge> out;
  for (const SceneNode& n : graph.nodes) {
    if (n.parent < 0) continue;
    const SceneNode& p = graph.nodes[static_cast<std::size_t>(n.parent)];
    out.push_back({p.object.id, n.object.id, n.relation, n.offset});
  }
  return out;
}

Relation relation_of_offset(const Eigen::Vector2d& offset) {
  if (offset.x() == 0.0 && offset.y() == 0.0) return Relation::Right;
  return relation_for_angle(std::atan2(offset.y(), offset.x()));
}

SceneGraph build_scene_graph(const geometry::Layout& layout, const SceneGraphOptions& options) {
  SceneGraph graph;
  graph.frame = layout;
  graph.frame.objects.clear();
  const auto& objects = layout.objects;
  const std::size_t n = objects.size();

  std::map<int, std::size_t> by_id;
  for (std::size_t i = 0; i < n; ++i) {
    if (!by_id.emplace(objects[i].id, i).second) {
      throw InputError("scene graph: object id " + std::to_string(objects[i].id) + " is used twice");
    }
  }
  for (const auto& o : objects) {
    if (o.on != 0 && by_id.count(o.on) == 0) {
      throw InputError("scene graph: object " + std::to_string(o.id) + " is 'on' " + std::to_string(o.on) +
                       ", which is not in the layout");
    }
    if (o.on == o.id) throw InputError("scene graph: object " + std::to_string(o.id) + " is 'on' itself");
  }

  if (options.centre == SceneCentre::Objects && n > 0) {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (const auto& o : objects) sum += o.position;
    graph.centre = sum / static_cast<double>(n);
  }
  if (n == 0) return graph;

  // Eq. 5: the root, among the objects on the table.
  std::size_t root = n;
  double root_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    if (objects[i].on != 0) continue;
    const double d = distance2(objects[i].position, graph.centre);
    if (root == n || d < root_d || (d == root_d && objects[i].id < objects[root].id)) {
      root = i;
      root_d = d;
    }
  }
  if (root == n) throw InputError("scene graph: every object rests on another ('on' cycle)");

  // Eq. 6, greedily: best[i] = least distance of unassigned object i to the
  // graph and the node realising it (for stacked objects: their support).
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> best(n, kInf);
  std::vector<int> best_node(n, -1);  // index into graph.nodes
  std::vector<bool> assigned(n, false);
  std::vector<int> node_of(n, -1);

  auto add = [&](std::size_t i, int parent) {
    assigned[i] = true;
    SceneNode node;
    node.object = objects[i];
    node.parent = parent;
    if (parent >= 0) {
      SceneNode& p = graph.nodes[static_cast<std::size_t>(parent)];
      node.offset = objects[i].position - p.object.position;
      node.relation = objects[i].on == p.object.id ? Relation::On : relation_of_offset(node.offset);
      p.children.push_back(static_cast<int>(graph.nodes.size()));
    }
    const int index = static_cast<int>(graph.nodes.size());
    node_of[i] = index;
    graph.nodes.push_back(std::move(node));
    // Update the unassigned objects' distances to the graph.
    const auto& added = objects[i];
    for (std::size_t u = 0; u < n; ++u) {
      if (assigned[u]) continue;
      const auto& o = objects[u];
      if (o.on != 0) {
        if (o.on == added.id) {
          best[u] = distance2(o.position, added.position);
          best_node[u] = index;
        }
        continue;
      }
      const double d = distance2(o.position, added.position);
      if (d < best[u] || (d == best[u] && best_node[u] >= 0 &&
                          added.id < graph.nodes[static_cast<std::size_t>(best_node[u])].object.id)) {
        best[u] = d;
        best_node[u] = index;
      }
    }
  };

  add(root, -1);
  for (std::size_t step = 1; step < n; ++step) {
    std::size_t next = n;
    for (std::size_t u = 0; u < n; ++u) {
      if (assigned[u] || best_node[u] < 0) continue;
      if (next == n || best[u] < best[next] || (best[u] == best[next] && objects[u].id < objects[next].id)) {
        next = u;
      }
    }
    if (next == n) throw InputError("scene graph: objects rest on each other in a cycle ('on')");
    add(next, best_node[next]);
  }
  return graph;
}

std::optional<std::string> check_scene_graph(const SceneGraph& graph) {
  const int n = static_cast<int>(graph.nodes.size());
  std::set<int> ids;
  for (int i = 0; i < n; ++i) {
    const SceneNode& node = graph.nodes[static_cast<std::size_t>(i)];
    if (!ids.insert(node.object.id).second)
      return "object id " + std::to_string(node.object.id) + " is used twice";
    if (i == 0 && node.parent != -1) return std::string("node 0 (the root) has a parent");
    if (i > 0 && (node.parent < 0 || node.parent >= i)) {
      return "node " + std::to_string(i) + " (object " + std::to_string(node.object.id) +
             ") has parent index " + std::to_string(node.parent) + ": parents come before their children";
    }
    for (int c : node.children) {
      if (c <= i || c >= n || graph.nodes[static_cast<std::size_t>(c)].parent != i) {
        return "node " + std::to_string(i) + " lists child " + std::to_string(c) + ", whose parent is not it";
      }
    }
    if (i > 0) {
      const auto& siblings = graph.nodes[static_cast<std::size_t>(node.parent)].children;
      if (std::count(siblings.begin(), siblings.end(), i) != 1) {
        return "node " + std::to_string(i) + " is not listed once among its parent's children";
      }
    }
  }
  return std::nullopt;
}

void reposition(SceneGraph& graph) {
  for (std::size_t i = 0; i < graph.nodes.size(); ++i) {
    SceneNode& node = graph.nodes[i];
    if (node.parent < 0) {
      node.offset.setZero();
      continue;
    }
    node.object.position = graph.nodes[static_cast<std::size_t>(node.parent)].object.position + node.offset;
  }
}

geometry::Layout layout_from_graph(const SceneGraph& graph) {
  if (auto problem = check_scene_graph(graph)) throw InputError("layout_from_graph: " + *problem);
  SceneGraph g = graph;
  reposition(g);
  geometry::Layout layout = g.frame;
  layout.objects.clear();
  std::set<int> ids;
  for (const SceneNode& node : g.nodes) {
    geometry::LayoutObject o = node.object;
    o.on = (node.parent >= 0 && node.relation == Relation::On)
               ? g.nodes[static_cast<std::size_t>(node.parent)].object.id
               : 0;
    ids.insert(o.id);
    layout.objects.push_back(std::move(o));
  }
  std::sort(layout.objects.begin(), layout.objects.end(),
            [](const auto& a, const auto& b) { return a.id < b.id; });
  layout.support_id = ids.count(1) == 0 ? 1 : (ids.empty() ? 1 : *ids.rbegin() + 1);
  return layout;
}

}  // namespace gopla::datagen
