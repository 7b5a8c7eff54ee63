// Mutation: functionally similar category replacement with resampled sizes.
#include "gopla/datagen/mutation.hpp"

#include <algorithm>
#include <set>

#include "gopla/kernel/error.hpp"

namespace gopla::datagen {
namespace {

// Mutates the objects pointed to, visited in ascending id order.
// `supporting`: ids of the objects others rest on.
std::vector<MutationRecord> mutate_objects(std::vector<geometry::LayoutObject*> objects,
                                           const std::set<int>& supporting,
                                           const geometry::CategoryTable& table, Rng& rng,
                                           const MutationOptions& options) {
  for (const std::string& name : options.library) {
    if (table.find(name) == nullptr)
      throw InputError("mutation: library category '" + name + "' is not in the table");
  }
  std::sort(objects.begin(), objects.end(), [](const auto* a, const auto* b) { return a->id < b->id; });
  // Check everything before changing anything (the graph overload works in place).
  std::vector<const geometry::Category*> resolved;
  for (const geometry::LayoutObject* o : objects) {
    const geometry::Category* self = table.resolve(o->category);
    if (self == nullptr)
      throw InputError("mutation: object " + std::to_string(o->id) + " has category '" + o->category +
                       "', which is not in the category table");
    resolved.push_back(self);
  }
  std::vector<MutationRecord> records;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    geometry::LayoutObject* o = objects[i];
    const geometry::Category* self = resolved[i];
    if (!rng.bernoulli(options.probability)) continue;
    const auto candidates =
        mutation_candidates(table, self->name, options.tau_p, options.library, supporting.count(o->id) > 0);
    if (candidates.empty()) continue;
    const auto& [name, similarity] = candidates[static_cast<std::size_t>(rng.below(candidates.size()))];
    const geometry::SizeRange range = mutation_size_range(table, name);
    Eigen::Vector3d size;
    for (int a = 0; a < 3; ++a) size[a] = rng.uniform(range.min[a], range.max[a]);
    records.push_back({o->id, o->category, name, similarity, size});
    o->category = name;
    o->size = size;
  }
  return records;
}

}  // namespace

geometry::SizeRange mutation_size_range(const geometry::CategoryTable& table, const std::string& category) {
  const geometry::Category* c = table.resolve(category);
  if (c == nullptr) throw InputError("mutation: category '" + category + "' is not in the category table");
  geometry::SizeRange range{c->size_min, c->size_max};
  if (!geometry::is_procedural_category(c->name)) return range;
  const geometry::SizeRange procedural = geometry::procedural_size_range(c->name);
  for (int a = 0; a < 3; ++a) {
    const float lo = std::max(range.min[a], procedural.min[a]);
    const float hi = std::min(range.max[a], procedural.max[a]);
    if (lo <= hi) {
      range.min[a] = lo;
      range.max[a] = hi;
    }
  }
  return range;
}

std::vector<std::pair<std::string, double>> mutation_candidates(const geometry::CategoryTable& table,
                                                                const std::string& category, double tau_p,
                                                                const std::vector<std::string>& library,
                                                                bool must_support) {
  const geometry::Category* self = table.resolve(category);
  if (self == nullptr) throw InputError("mutation: category '" + category + "' is not in the category table");
  std::vector<std::pair<std::string, double>> out;
  for (const auto& [name, s] : geometry::similar_categories(table, self->name, tau_p)) {
    if (name == self->name || !(s > tau_p)) continue;
    if (!library.empty() && std::find(library.begin(), library.end(), name) == library.end()) continue;
    if (must_support && !table.find(name)->supports) continue;
    out.emplace_back(name, s);
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  return out;
}

MutationResult mutate(const geometry::Layout& layout, const geometry::CategoryTable& table, Rng& rng,
                      const MutationOptions& options) {
  MutationResult result;
  result.layout = layout;
  std::vector<geometry::LayoutObject*> objects;
  std::set<int> supporting;
  for (auto& o : result.layout.objects) {
    objects.push_back(&o);
    if (o.on != 0) supporting.insert(o.on);
  }
  result.mutations = mutate_objects(std::move(objects), supporting, table, rng, options);
  return result;
}

std::vector<MutationRecord> mutate(SceneGraph& graph, const geometry::CategoryTable& table, Rng& rng,
                                   const MutationOptions& options) {
  std::vector<geometry::LayoutObject*> objects;
  std::set<int> supporting;  // in a graph, `on` is the relation of an edge
  for (auto& n : graph.nodes) {
    objects.push_back(&n.object);
    if (n.parent >= 0 && n.relation == Relation::On) {
      supporting.insert(graph.nodes[static_cast<std::size_t>(n.parent)].object.id);
    }
  }
  return mutate_objects(std::move(objects), supporting, table, rng, options);
}

}  // namespace gopla::datagen
