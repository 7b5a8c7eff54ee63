// gopla mesh info|export|categories: meshes from files (OBJ, PLY, STL via
// assimp) or from the procedural library (a category name and a seed).
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "app.hpp"
#include "gopla/geometry/mesh_io.hpp"
#include "gopla/geometry/procedural.hpp"
#include "gopla/kernel/error.hpp"
#include "output_files.hpp"

namespace gopla::app {
namespace {

struct MeshArgs {
  std::string what;  // FILE or CATEGORY
  std::uint64_t seed = 0;
  bool json = false;
  std::string out;
};

struct Resolved {
  Mesh mesh;
  std::string source;
  std::string category;  // procedural only
};

// A path (an existing file, or anything with a folder or an extension) is read
// as a mesh file; anything else must be a procedural category.
Resolved resolve(const MeshArgs& args, const GlobalOptions& options) {
  const std::filesystem::path path(args.what);
  const bool looks_like_file =
      std::filesystem::exists(path) || path.has_extension() || path.has_parent_path();
  if (looks_like_file && !geometry::is_procedural_category(args.what)) {
    auto warn = [&options](const std::string& message) {
      if (!options.quiet) spdlog::warn("{}", message);
    };
    return {geometry::load_mesh(path, warn), args.what, ""};
  }
  return {geometry::make_procedural_mesh(args.what, args.seed),
          "procedural:" + args.what + ":" + std::to_string(args.seed), args.what};
}

nlohmann::json vec(const Eigen::Vector3f& v) {
  return nlohmann::json::array({v.x(), v.y(), v.z()});
}

std::string text(const Eigen::Vector3f& v, const char* sep) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(4) << v.x() << sep << v.y() << sep << v.z();
  return out.str();
}

int info(const MeshArgs& args, const GlobalOptions& options) {
  const Resolved r = resolve(args, options);
  const Eigen::AlignedBox3f box = r.mesh.bounds();
  const bool closed = r.mesh.is_closed();
  const bool colours = r.mesh.vertex_rgb.cols() == r.mesh.vertices.cols();
  if (args.json) {
    nlohmann::json j{{"source", r.source},
                     {"vertices", r.mesh.vertices.cols()},
                     {"faces", r.mesh.faces.cols()},
                     {"bounds_min", vec(box.min())},
                     {"bounds_max", vec(box.max())},
                     {"size", vec(box.sizes())},
                     {"surface_area", r.mesh.surface_area()},
                     {"closed", closed},
                     {"vertex_colours", colours},
                     {"units", "m"}};
    if (closed) j["volume"] = geometry::signed_volume(r.mesh);
    if (!r.category.empty()) {
      const geometry::SizeRange range = geometry::procedural_size_range(r.category);
      j["category"] = r.category;
      j["seed"] = args.seed;
      j["size_range"] = {{"min", vec(range.min)}, {"max", vec(range.max)}};
    }
    std::cout << j.dump(2) << '\n';
    return kOk;
  }
  std::cout << "source:    " << r.source << "\n"
            << "vertices:  " << r.mesh.vertices.cols() << "\n"
            << "faces:     " << r.mesh.faces.cols() << "\n"
            << "size:      " << text(box.sizes(), " x ") << " m\n"
            << "bounds:    [" << text(box.min(), " ") << "] .. [" << text(box.max(), " ") << "] m\n"
            << "area:      " << r.mesh.surface_area() << " m^2\n"
            << "closed:    " << (closed ? "yes" : "no");
  if (closed) std::cout << " (volume " << geometry::signed_volume(r.mesh) << " m^3)";
  std::cout << "\ncolours:   " << (colours ? "per vertex" : "uniform") << "\n";
  return kOk;
}

int export_ply(const MeshArgs& args, const GlobalOptions& options) {
  check_output_file(args.out, "--out", {".ply"});
  const Resolved r = resolve(args, options);
  write_atomically(
      args.out, [&](const std::filesystem::path& temporary) { geometry::save_mesh_ply(r.mesh, temporary); });
  if (!options.quiet) {
    spdlog::info("{}: {} vertices, {} faces from {}", args.out, r.mesh.vertices.cols(), r.mesh.faces.cols(),
                 r.source);
  }
  return kOk;
}

int categories(bool json) {
  nlohmann::json all = nlohmann::json::array();
  for (const std::string& name : geometry::procedural_categories()) {
    const geometry::ProceduralCategory& c = geometry::procedural_category(name);
    if (json) {
      all.push_back({{"name", name},
                     {"size_min", vec(c.size.min)},
                     {"size_max", vec(c.size.max)},
                     {"closed", c.closed}});
    } else {
      std::cout << std::left << std::setw(14) << name << " " << text(c.size.min, " x ") << " .. "
                << text(c.size.max, " x ") << " m\n";
    }
  }
  if (json) std::cout << all.dump(2) << '\n';
  return kOk;
}

}  // namespace

Command add_mesh_command(CLI::App& app, const GlobalOptions& options) {
  auto* cmd =
      app.add_subcommand("mesh", "mesh files and the procedural mesh library (info, export, categories)");
  cmd->require_subcommand(1);
  auto args = std::make_shared<MeshArgs>();

  auto* info_cmd =
      cmd->add_subcommand("info", "vertices, faces, size (m), surface area, closed or not, source");
  info_cmd->add_option("mesh", args->what, "a mesh file (OBJ, PLY, STL) or a procedural category")
      ->required();
  info_cmd->add_option("--seed", args->seed, "seed of the procedural instance")->default_val(0);
  info_cmd->add_flag("--json", args->json, "print JSON");

  auto* export_cmd =
      cmd->add_subcommand("export", "write a mesh (file or procedural category) as binary PLY");
  export_cmd->add_option("mesh", args->what, "a mesh file (OBJ, PLY, STL) or a procedural category")
      ->required();
  export_cmd->add_option("out", args->out, "the PLY file to write")->required();
  export_cmd->add_option("--seed", args->seed, "seed of the procedural instance")->default_val(0);

  auto* list_cmd = cmd->add_subcommand("categories", "the procedural categories and their size ranges");
  list_cmd->add_flag("--json", args->json, "print JSON");

  return [&options, args, info_cmd, export_cmd]() {
    if (info_cmd->parsed()) return info(*args, options);
    if (export_cmd->parsed()) return export_ply(*args, options);
    return categories(args->json);
  };
}

}  // namespace gopla::app
