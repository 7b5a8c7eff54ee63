// Table-top layouts: YAML in, rendered RGB-D scene out.
#include "gopla/geometry/layout.hpp"

#include <algorithm>
#include <map>
#include <set>

#include <yaml-cpp/yaml.h>

#include "gopla/geometry/backproject.hpp"
#include "gopla/geometry/mesh_io.hpp"
#include "gopla/geometry/procedural.hpp"
#include "gopla/geometry/render.hpp"
#include "gopla/geometry/support.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/kernel/input_limits.hpp"

namespace gopla::geometry {

namespace {

using Rgb8 = Eigen::Matrix<std::uint8_t, 3, 1>;

struct Reader {
  std::string file;
  [[nodiscard]] std::string at(const YAML::Node& n) const {
    const YAML::Mark m = n.Mark();
    return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) + ": error: ";
  }
  [[nodiscard]] Eigen::VectorXd numbers(const YAML::Node& n, int count, const std::string& what) const {
    if (!n.IsSequence() || static_cast<int>(n.size()) != count) {
      throw InputError(at(n) + "'" + what + "' must be a list of " + std::to_string(count) + " numbers");
    }
    Eigen::VectorXd v(count);
    for (int i = 0; i < count; ++i) {
      try {
        v(i) = n[static_cast<std::size_t>(i)].as<double>();
      } catch (const YAML::Exception&) {
        throw InputError(at(n[static_cast<std::size_t>(i)]) + "'" + what + "' must hold numbers");
      }
    }
    return v;
  }
  template <typename T>
  [[nodiscard]] T scalar(const YAML::Node& n, const std::string& what) const {
    try {
      return n.as<T>();
    } catch (const YAML::Exception&) {
      throw InputError(at(n) + "'" + what + "' has the wrong type");
    }
  }
  [[nodiscard]] Rgb8 colour(const YAML::Node& n) const {
    if (n.IsScalar()) {
      if (auto c = colour_by_name(n.Scalar())) return *c;
      throw InputError(
          at(n) + "unknown colour '" + n.Scalar() +
          "' (red, green, blue, yellow, orange, purple, pink, brown, black, white, grey or [r, g, b])");
    }
    const Eigen::VectorXd v = numbers(n, 3, "colour");
    return v.cwiseMax(0).cwiseMin(255).cast<std::uint8_t>();
  }
};

}  // namespace

std::optional<Rgb8> colour_by_name(const std::string& name) {
  static const std::map<std::string, Rgb8> kColours{
      {"red", {200, 30, 30}},     {"green", {40, 160, 60}},   {"blue", {40, 70, 200}},
      {"yellow", {230, 210, 40}}, {"orange", {240, 130, 20}}, {"purple", {130, 50, 160}},
      {"pink", {240, 130, 180}},  {"brown", {120, 75, 40}},   {"black", {25, 25, 25}},
      {"white", {240, 240, 240}}, {"grey", {128, 128, 128}},  {"gray", {128, 128, 128}}};
  auto it = kColours.find(name);
  if (it == kColours.end()) return std::nullopt;
  return it->second;
}

Layout read_layout(const std::filesystem::path& file) {
  Reader r{file.string()};
  YAML::Node root;
  try {
    limits::check_file_size(limits::kYamlBytes, file.string());
    root = YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    throw InputError(file.string() + ": cannot read the layout file");
  } catch (const YAML::ParserException& e) {
    throw InputError(file.string() + ":" + std::to_string(e.mark.line + 1) + ":" +
                     std::to_string(e.mark.column + 1) + ": error: invalid YAML: " + e.msg);
  }
  if (!root.IsMap() || !root["support"] || !root["objects"] || !root["objects"].IsSequence()) {
    throw InputError(file.string() +
                     ":1:1: error: a layout needs 'support' (a map with 'size') and 'objects' (a list)");
  }
  Layout layout;
  layout.source = file.string();
  const YAML::Node support = root["support"];
  if (!support.IsMap() || !support["size"])
    throw InputError(r.at(support) + "'support' needs 'size: [x, y]'");
  layout.support_size = r.numbers(support["size"], 2, "support.size");
  if ((layout.support_size.array() <= 0).any())
    throw InputError(r.at(support["size"]) + "support size must be positive");
  if (support["colour"]) layout.support_colour = r.colour(support["colour"]);
  if (const YAML::Node cam = root["camera"]) {
    if (!cam.IsMap()) throw InputError(r.at(cam) + "'camera' must be a map");
    auto& k = layout.camera.intrinsics;
    if (cam["eye"]) layout.camera.eye = r.numbers(cam["eye"], 3, "camera.eye");
    if (cam["target"]) layout.camera.target = r.numbers(cam["target"], 3, "camera.target");
    if (cam["width"]) k.width = r.scalar<int>(cam["width"], "camera.width");
    if (cam["height"]) k.height = r.scalar<int>(cam["height"], "camera.height");
    if (cam["fx"]) k.fx = k.fy = r.scalar<double>(cam["fx"], "camera.fx");
    k.cx = (k.width - 1) / 2.0;
    k.cy = (k.height - 1) / 2.0;
    if (!k.valid()) throw InputError(r.at(cam) + "camera intrinsics must be positive");
  }
  std::set<int> ids;
  for (const YAML::Node& node : root["objects"]) {
    if (!node.IsMap()) throw InputError(r.at(node) + "each object must be a map (id, class, position, ...)");
    for (const char* key : {"id", "class", "position"}) {
      if (!node[key]) throw InputError(r.at(node) + "object needs '" + key + "'");
    }
    for (const auto& kv : node) {
      const std::string key = kv.first.Scalar();
      static const std::set<std::string> kKeys{"id",     "class", "position", "yaw",  "size",
                                               "colour", "on",    "seed",     "mesh", "print"};
      if (kKeys.count(key) == 0) {
        throw InputError(r.at(kv.first) + "unknown object field '" + key +
                         "' (expected id, class, position, yaw, size, colour, on, seed, mesh, print)");
      }
    }
    LayoutObject o;
    o.id = r.scalar<int>(node["id"], "id");
    if (o.id <= 0 || o.id > 65534) throw InputError(r.at(node["id"]) + "object ids run from 1 to 65534");
    if (!ids.insert(o.id).second)
      throw InputError(r.at(node["id"]) + "object id " + std::to_string(o.id) + " is used twice");
    o.category = r.scalar<std::string>(node["class"], "class");
    o.position = r.numbers(node["position"], 2, "position");
    if (node["yaw"]) o.yaw = r.scalar<double>(node["yaw"], "yaw");
    if (node["size"]) {
      o.size = r.numbers(node["size"], 3, "size");
      if ((o.size->array() <= 0).any()) throw InputError(r.at(node["size"]) + "sizes must be positive");
    }
    if (node["colour"]) o.colour = r.colour(node["colour"]);
    if (node["on"]) o.on = r.scalar<int>(node["on"], "on");
    if (node["seed"]) o.seed = r.scalar<std::uint64_t>(node["seed"], "seed");
    if (node["print"]) o.print = r.scalar<std::uint64_t>(node["print"], "print");
    if (node["mesh"]) {
      o.mesh = r.scalar<std::string>(node["mesh"], "mesh");
      if (o.mesh.is_relative()) o.mesh = file.parent_path() / o.mesh;
      if (!std::filesystem::exists(o.mesh))
        throw InputError(r.at(node["mesh"]) + "mesh file '" + o.mesh.string() + "' does not exist");
    }
    layout.objects.push_back(std::move(o));
  }
  layout.support_id = ids.count(1) == 0 ? 1 : *ids.rbegin() + 1;
  for (const LayoutObject& o : layout.objects) {
    if (o.on != 0 && ids.count(o.on) == 0) {
      throw InputError(file.string() + ": object " + std::to_string(o.id) + " is 'on' " +
                       std::to_string(o.on) + ", which is not in the layout");
    }
  }
  return layout;
}

RenderedLayout render_layout(const Layout& layout, const LayoutRenderOptions& options) {
  RenderedLayout out;
  Renderer renderer;
  // The table: a 3 cm slab whose top is z = 0.
  Mesh table = make_box_mesh(Eigen::Vector3f(static_cast<float>(layout.support_size.x()),
                                             static_cast<float>(layout.support_size.y()), 0.03f));
  table.rgb = layout.support_colour;
  Eigen::Isometry3d T_table = Eigen::Isometry3d::Identity();
  T_table.translation().z() = -0.015;
  renderer.add_instance(renderer.add_asset(table, BvhBuild::Fast), T_table,
                        static_cast<std::uint16_t>(layout.support_id), "table");

  std::map<int, double> top;  // object id -> height of its top
  std::vector<const LayoutObject*> pending;
  for (const LayoutObject& o : layout.objects) pending.push_back(&o);
  // Objects on others are placed after those they rest on.
  std::stable_sort(pending.begin(), pending.end(),
                   [](const LayoutObject* a, const LayoutObject* b) { return (a->on != 0) < (b->on != 0); });
  out.models.resize(layout.objects.size());
  out.T_world_object.resize(layout.objects.size());
  for (const LayoutObject* o : pending) {
    Mesh mesh = layout_object_mesh(*o);
    const auto index = static_cast<std::size_t>(o - layout.objects.data());
    double z = 0;
    if (o->on != 0) {
      auto it = top.find(o->on);
      if (it == top.end())
        throw InputError(layout.source + ": object " + std::to_string(o->id) + " rests on " +
                         std::to_string(o->on) + ", which rests on another object");
      z = it->second;
    }
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::AngleAxisd(o->yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T.translation() << o->position.x(), o->position.y(), z;
    top[o->id] = z + mesh.bounds().max().z();
    renderer.add_instance(renderer.add_asset(mesh, BvhBuild::Fast), T, static_cast<std::uint16_t>(o->id),
                          o->category, o->colour,
                          o->print ? std::optional<SurfacePrint>(SurfacePrint{*o->print}) : std::nullopt);
    out.models[index] =
        make_object_model(std::move(mesh), o->category, layout_object_source(*o), 512, o->seed);
    if (o->colour) out.models[index].mesh.rgb = *o->colour;
    out.T_world_object[index] = T;
  }
  out.T_world_camera = layout_camera_pose(layout.camera);
  Scene& scene = out.scene;
  scene.source = layout.source.empty() ? "<layout>" : layout.source;
  RenderOptions render_options;
  render_options.threads = options.threads;
  scene.frame = renderer.render(layout.camera.intrinsics, out.T_world_camera, render_options);
  if (options.depth_noise)
    add_depth_noise(scene.frame.depth, layout.camera.intrinsics, *options.depth_noise, options.noise_seed,
                    &scene.frame.instances);
  // The scene names the objects the camera sees: one hidden behind another or
  // out of view keeps its mesh and pose in `models`, not a class without pixels.
  if (!scene.frame.instances.empty()) {
    std::vector<char> seen(65536, 0);
    for (const std::uint16_t id : scene.frame.instances.data) seen[id] = 1;
    std::erase_if(scene.frame.classes,
                  [&](const auto& entry) { return seen[static_cast<std::uint16_t>(entry.first)] == 0; });
  }
  scene.frame.T_world_camera = out.T_world_camera;
  scene.support_instance = layout.support_id;
  scene.cloud = backproject(scene.frame);
  if (scene.cloud.empty()) throw InputError(scene.source + ": the camera sees nothing of the layout");
  std::vector<Eigen::Index> on_table;
  for (Eigen::Index i = 0; i < scene.cloud.size(); ++i) {
    if (scene.cloud.has_instance() && scene.cloud.instance(i) == layout.support_id) on_table.push_back(i);
  }
  scene.support = fit_support_plane(on_table.size() >= 100 ? scene.cloud.select(on_table) : scene.cloud);
  return out;
}

}  // namespace gopla::geometry
