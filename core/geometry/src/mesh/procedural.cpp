// The procedural category table, make_procedural_mesh and the public primitives.
#include "gopla/geometry/procedural.hpp"

#include <algorithm>
#include <map>

#include "gopla/kernel/error.hpp"
#include "mesh/procedural_shapes.hpp"

namespace gopla::geometry {
namespace {

const std::map<std::string, detail::CategoryBuilder>& table() {
  static const std::map<std::string, detail::CategoryBuilder> built = [] {
    std::vector<detail::CategoryBuilder> list;
    detail::add_tableware(list);
    detail::add_containers(list);
    detail::add_electronics(list);
    detail::add_stationery(list);
    detail::add_household(list);
    std::map<std::string, detail::CategoryBuilder> out;
    for (auto& entry : list) out.emplace(entry.info.name, std::move(entry));
    return out;
  }();
  return built;
}

const detail::CategoryBuilder& builder(const std::string& name) {
  const auto& all = table();
  const auto it = all.find(name);
  if (it != all.end()) return it->second;
  std::string known;
  for (const auto& [key, entry] : all) known += (known.empty() ? "" : ", ") + key;
  throw InputError("unknown procedural category '" + name + "' (known: " + known + ")");
}

}  // namespace

std::vector<std::string> procedural_categories() {
  std::vector<std::string> names;
  for (const auto& [name, entry] : table()) names.push_back(name);
  return names;
}

bool is_procedural_category(const std::string& name) {
  return table().count(name) > 0;
}

const ProceduralCategory& procedural_category(const std::string& name) {
  return builder(name).info;
}

SizeRange procedural_size_range(const std::string& category) {
  return builder(category).info.size;
}

Mesh make_procedural_mesh(const std::string& category, std::uint64_t seed) {
  const detail::CategoryBuilder& entry = builder(category);
  // Each category draws from its own stream: seed 7 of a mug and of a bowl are unrelated.
  detail::RandomDraw draw(seed ^ detail::stable_hash(category));
  return detail::finish(entry.build(draw, entry.info.size), entry.info.size);
}

Mesh make_box_mesh(const Eigen::Vector3f& size) {
  return detail::box(-0.5f * size, 0.5f * size);
}

Mesh make_sphere_mesh(float radius, int segments) {
  return detail::ellipsoid(Eigen::Vector3f::Constant(radius), segments);
}

Mesh make_cylinder_mesh(float radius, float height, int segments) {
  return detail::cylinder(radius, 0.0f, height, segments);
}

Mesh make_lathe_mesh(const std::vector<Eigen::Vector2f>& profile, int segments) {
  return detail::lathe(profile, segments);
}

double signed_volume(const Mesh& mesh) {
  double volume = 0;
  for (Eigen::Index f = 0; f < mesh.faces.cols(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.faces(0, f)).cast<double>();
    const Eigen::Vector3d b = mesh.vertices.col(mesh.faces(1, f)).cast<double>();
    const Eigen::Vector3d c = mesh.vertices.col(mesh.faces(2, f)).cast<double>();
    volume += a.dot(b.cross(c));
  }
  return volume / 6.0;
}

}  // namespace gopla::geometry
