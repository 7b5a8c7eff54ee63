// Asset sampler `assets`: which mesh and colour each object of a scene gets.
// Every object gets one of `shapes` procedural instances of its category (its
// `seed`: another shape, e.g. a mug with another handle; a bounded set, so
// that the refiner's per-asset fields are reused); where `mesh_dir` holds meshes for its category -- files
// `<category>*.obj|ply|stl` or any mesh in a folder `<category>/` (spaces in
// names as `_` too) -- one of them is drawn instead. Its colour (the layout's,
// else the mesh's) is varied in HSV by up to `hue`, `saturation` and `value`.
//
//   - id: assets
//     kind: asset_sampler
//     plugin: assets
//     params: { hue: 0.04, saturation: 0.15, value: 0.2 }
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "gopla/datagen/rng.hpp"
#include "gopla/datagen/stages.hpp"
#include "gopla/geometry/categories.hpp"
#include "gopla/kernel/param_binding.hpp"
#include "gopla/kernel/plugin.hpp"

namespace gopla::plugins::assets {

namespace {

using Rgb8 = Eigen::Matrix<std::uint8_t, 3, 1>;

bool is_mesh_file(const std::filesystem::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".obj" || ext == ".ply" || ext == ".stl";
}

std::string underscored(std::string s) {
  std::replace(s.begin(), s.end(), ' ', '_');
  return s;
}

// Meshes per category name, sorted by path (a directory listing's order is not fixed).
std::map<std::string, std::vector<std::filesystem::path>> index_meshes(
    const std::filesystem::path& dir, const std::vector<std::string>& names) {
  std::map<std::string, std::vector<std::filesystem::path>> out;
  if (dir.empty()) return out;
  if (!std::filesystem::is_directory(dir))
    throw InputError("assets: mesh_dir '" + dir.string() + "' is not a folder");
  for (const std::string& name : names) {
    std::vector<std::filesystem::path>& files = out[name];
    for (const std::string& stem : {name, underscored(name)}) {
      const std::filesystem::path folder = dir / stem;
      if (std::filesystem::is_directory(folder))
        for (const auto& e : std::filesystem::recursive_directory_iterator(folder))
          if (e.is_regular_file() && is_mesh_file(e.path())) files.push_back(e.path());
      for (const auto& e : std::filesystem::directory_iterator(dir))
        if (e.is_regular_file() && is_mesh_file(e.path()) && e.path().stem().string().rfind(stem, 0) == 0)
          files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    files.erase(std::unique(files.begin(), files.end()), files.end());
    if (files.empty()) out.erase(name);
  }
  return out;
}

Eigen::Vector3d rgb_to_hsv(const Rgb8& c) {
  const Eigen::Vector3d v = c.cast<double>() / 255.0;
  const double mx = v.maxCoeff(), mn = v.minCoeff(), d = mx - mn;
  double h = 0;
  if (d > 1e-9) {
    if (mx == v[0])
      h = std::fmod((v[1] - v[2]) / d + 6.0, 6.0);
    else if (mx == v[1])
      h = (v[2] - v[0]) / d + 2.0;
    else
      h = (v[0] - v[1]) / d + 4.0;
    h /= 6.0;
  }
  return {h, mx > 0 ? d / mx : 0.0, mx};
}

Rgb8 hsv_to_rgb(const Eigen::Vector3d& hsv) {
  const double h = hsv[0] * 6.0, s = hsv[1], v = hsv[2];
  const int i = static_cast<int>(std::floor(h)) % 6;
  const double f = h - std::floor(h), p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  Eigen::Vector3d rgb;
  switch (i) {
    case 0:
      rgb << v, t, p;
      break;
    case 1:
      rgb << q, v, p;
      break;
    case 2:
      rgb << p, v, t;
      break;
    case 3:
      rgb << p, q, v;
      break;
    case 4:
      rgb << t, p, v;
      break;
    default:
      rgb << v, p, q;
      break;
  }
  return (rgb * 255.0).array().round().cwiseMax(0).cwiseMin(255).cast<std::uint8_t>();
}

}  // namespace

// The stage's parameters, each declared once (gopla/kernel/param_binding.hpp).
struct AssetsOptions {
  std::optional<std::filesystem::path> mesh_dir;  // unset: procedural shapes only
  int shapes = 0;
  double hue = 0, saturation = 0, value = 0;
};

const ParamBindings<AssetsOptions>& assets_params() {
  using O = AssetsOptions;
  static const auto bindings =
      ParamBindings<O>()
          .bind(&O::mesh_dir,
                ParamSpec::path("mesh_dir")
                    .describe("folder of user meshes: <category>*.obj|ply|stl or <category>/...; "
                              "unset: procedural only"))
          .bind(&O::shapes,
                ParamSpec::integer("shapes")
                    .def(16)
                    .range(1, 1000000)
                    .describe("procedural instances per category to draw from (1: keep each object's)"))
          .bind(&O::hue,
                ParamSpec::real("hue").def(0.04).range(0, 0.5).describe("hue shift, at most (turns)"))
          .bind(&O::saturation,
                ParamSpec::real("saturation").def(0.15).range(0, 1).describe("saturation change, at most"))
          .bind(&O::value, ParamSpec::real("value").def(0.2).range(0, 1).describe(
                               "brightness change, at most (relative)"));
  return bindings;
}

class AssetSampler final : public datagen::SceneTransform {
 public:
  explicit AssetSampler(const StageConfig& config)
      : AssetSampler(config, assets_params().read(config.params)) {}

  static PluginDescriptor describe() {
    return assets_params().declare(
        describe_kind(datagen::kinds::kAssetSampler, "assets", "1.0.0",
                      "procedural shape instances or user meshes per category, colour variation"));
  }

  datagen::GeneratedScene transform(const datagen::GenerationJob& job, datagen::GeneratedScene scene,
                                    RunContext& ctx) override {
    Rng rng(job.stream(datagen::salt_of(id_)));
    int from_files = 0;
    for (geometry::LayoutObject& o : scene.layout.objects) {
      ctx.check();
      // Four draws per object whatever it gets, so one object's choice does not shift the others'.
      const std::uint64_t shape = rng.next();
      const double dh = rng.uniform(-hue_, hue_), ds = rng.uniform(-saturation_, saturation_),
                   dv = rng.uniform(-value_, value_);
      if (auto it = meshes_.find(o.category); it != meshes_.end()) {
        o.mesh = it->second[shape % it->second.size()];
        ++from_files;
      } else if (shapes_ > 1) {
        o.seed = shape % static_cast<std::uint64_t>(shapes_);
      }
      const Rgb8 base = o.colour ? *o.colour : geometry::layout_object_mesh(o).rgb;
      Eigen::Vector3d hsv = rgb_to_hsv(base);
      hsv[0] = std::fmod(hsv[0] + dh + 1.0, 1.0);
      hsv[1] = std::clamp(hsv[1] + ds, 0.0, 1.0);
      hsv[2] = std::clamp(hsv[2] * (1.0 + dv), 0.0, 1.0);
      o.colour = hsv_to_rgb(hsv);
    }
    scene.history.push_back({{"stage", id_}, {"plugin", "assets"}, {"mesh_files", from_files}});
    return scene;
  }

 private:
  AssetSampler(const StageConfig& config, const AssetsOptions& o)
      : id_(config.id), shapes_(o.shapes), hue_(o.hue), saturation_(o.saturation), value_(o.value) {
    if (o.mesh_dir)
      meshes_ = index_meshes(*o.mesh_dir,
                             geometry::CategoryTable::load(geometry::CategoryTable::default_file()).names());
  }

  std::string id_;
  int shapes_;
  double hue_, saturation_, value_;
  std::map<std::string, std::vector<std::filesystem::path>> meshes_;
};

}  // namespace gopla::plugins::assets

GOPLA_PLUGIN_LIBRARY(registrar) {
  registrar.add<gopla::plugins::assets::AssetSampler>();
}
