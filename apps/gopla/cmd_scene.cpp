// gopla scene info SCENE [--json] [--objects FILE]: what a scene holds (size,
// valid depth, support plane, objects with their footprints on it).
// gopla scene export SCENE --ply OUT.ply [--pcd OUT.pcd] [--ascii] [--support-frame]:
// the coloured cloud with instance ids, for MeshLab / CloudCompare / PCL.
// gopla scene render LAYOUT.yaml --out DIR: a table-top layout rendered into a scene directory.
#include <iostream>
#include <memory>
#include <string>

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "app.hpp"
#include "gopla/geometry/cloud_io.hpp"
#include "gopla/geometry/footprint.hpp"
#include "gopla/geometry/layout.hpp"
#include "gopla/geometry/scene_io.hpp"
#include "gopla/geometry/support.hpp"
#include "gopla/kernel/error.hpp"
#include "output_files.hpp"

namespace gopla::app {
namespace {

struct SceneArgs {
  std::string scene;
  std::string objects;
  bool json = false;
  std::string ply, pcd;
  bool ascii = false;
  bool support_frame = false;
  std::string layout, out;
};

Scene load(const SceneArgs& args) {
  geometry::SceneReadOptions options;
  options.objects_file = args.objects;
  return geometry::read_scene(args.scene, options);
}

std::string class_of(const Scene& scene, int id) {
  const auto it = scene.frame.classes.find(id);
  return it == scene.frame.classes.end() ? std::string("unknown") : it->second;
}

nlohmann::json scene_info(const Scene& scene) {
  const Frame& frame = scene.frame;
  const CameraIntrinsics& cam = frame.camera;
  long valid = 0;
  for (const auto d : frame.depth.data) valid += d != 0 ? 1 : 0;
  nlohmann::json out = {
      {"source", scene.source},
      {"width", cam.width},
      {"height", cam.height},
      {"points", scene.cloud.size()},
      {"valid_depth_ratio",
       frame.depth.data.empty() ? 0.0 : static_cast<double>(valid) / frame.depth.data.size()},
      {"camera",
       {{"fx", cam.fx}, {"fy", cam.fy}, {"cx", cam.cx}, {"cy", cam.cy}, {"depth_scale", cam.depth_scale}}},
      {"has_rgb", !frame.rgb.empty()}};
  const SupportFrame& s = scene.support;
  nlohmann::json T = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) T.push_back(s.T_camera_support.matrix()(r, c));
  }
  out["support"] = {
      {"instance", scene.support_instance},
      {"class", scene.support_instance != 0 ? class_of(scene, scene.support_instance) : "unknown"},
      {"normal", {s.normal.x(), s.normal.y(), s.normal.z()}},
      {"offset", s.offset},
      {"inliers", s.inliers},
      {"camera_height", geometry::height_above(s, Eigen::Vector3d::Zero())},
      {"T_camera_support", T}};
  nlohmann::json objects = nlohmann::json::array();
  for (const auto& f : geometry::instance_footprints(scene)) {
    const geometry::Footprint& fp = f.footprint;
    const Eigen::Vector2d extent = fp.extent();
    objects.push_back({{"id", f.id},
                       {"class", class_of(scene, f.id)},
                       {"points", f.points},
                       {"center", {fp.center.x(), fp.center.y(), (fp.min_z + fp.max_z) / 2}},
                       {"size", {extent.x(), extent.y(), fp.max_z - fp.min_z}},
                       {"footprint_area", fp.area},
                       {"height_range", {fp.min_z, fp.max_z}}});
  }
  out["objects"] = objects;
  return out;
}

void print_info(const nlohmann::json& info) {
  std::cout << info["source"].get<std::string>() << ": " << info["width"] << "x" << info["height"] << ", "
            << info["points"] << " points, valid depth "
            << fmt::format("{:.1f}", 100 * info["valid_depth_ratio"].get<double>()) << "%\n";
  const auto& s = info["support"];
  std::cout << fmt::format(
      "support: {} (instance {}), plane {:.4f} {:.4f} {:.4f} {:+.4f}, {} inliers, camera {:.3f} m above it\n",
      s["class"].get<std::string>(), s["instance"].get<int>(), s["normal"][0].get<double>(),
      s["normal"][1].get<double>(), s["normal"][2].get<double>(), s["offset"].get<double>(),
      s["inliers"].get<long>(), s["camera_height"].get<double>());
  std::cout << info["objects"].size() << " objects (support frame: x right, y away, z up; metres):\n";
  for (const auto& o : info["objects"]) {
    std::cout << fmt::format(
        "  {:3d} {:<14} {:7d} points  size {:.3f} x {:.3f} x {:.3f}  at ({:+.3f}, {:+.3f}, {:.3f})\n",
        o["id"].get<int>(), o["class"].get<std::string>(), o["points"].get<long>(),
        o["size"][0].get<double>(), o["size"][1].get<double>(), o["size"][2].get<double>(),
        o["center"][0].get<double>(), o["center"][1].get<double>(), o["center"][2].get<double>());
  }
}

}  // namespace

Command add_scene_command(CLI::App& app, const GlobalOptions& options) {
  auto* cmd =
      app.add_subcommand("scene", "inspect or export an RGB-D scene (scene directory or organized PCD)");
  cmd->require_subcommand(1);
  auto args = std::make_shared<SceneArgs>();

  auto* info = cmd->add_subcommand("info", "size, valid depth, support plane, objects with their footprints");
  info->add_option("SCENE", args->scene, "scene directory or organized .pcd file")->required();
  info->add_flag("--json", args->json, "print JSON");
  info->add_option("--objects", args->objects,
                   "class names (id: class, or keyed by scene name) instead of the scene's")
      ->type_name("FILE");

  auto* exp = cmd->add_subcommand("export", "write the scene's coloured cloud with instance ids");
  exp->add_option("SCENE", args->scene, "scene directory or organized .pcd file")->required();
  exp->add_option("--ply", args->ply, "write a PLY file (binary little-endian unless --ascii)")
      ->type_name("OUT.ply");
  exp->add_option("--pcd", args->pcd, "write a PCD file (binary unless --ascii)")->type_name("OUT.pcd");
  exp->add_flag("--ascii", args->ascii, "write text instead of binary");
  exp->add_flag("--support-frame", args->support_frame,
                "points in the support frame (z up) instead of the camera's");

  auto* render = cmd->add_subcommand(
      "render", "render a table-top layout YAML into a scene directory (RGB-D + instances)");
  render->add_option("LAYOUT", args->layout, "layout YAML (support, objects, optional camera)")->required();
  render->add_option("--out", args->out, "scene directory to write")->required();

  return [&options, args, info, exp, render]() {
    if (render->parsed()) {
      check_output_folder(args->out, "--out");
      const geometry::RenderedLayout rendered = geometry::render_layout(geometry::read_layout(args->layout));
      geometry::write_scene(rendered.scene, args->out);
      if (!options.quiet) {
        spdlog::info("rendered {} objects into {} ({} points)", rendered.models.size(), args->out,
                     rendered.scene.cloud.size());
      }
      return kOk;
    }
    if (info->parsed()) {
      const nlohmann::json out = scene_info(load(*args));
      if (args->json) {
        std::cout << out.dump(2) << '\n';
      } else {
        print_info(out);
      }
      return kOk;
    }
    if (exp->parsed()) {
      if (args->ply.empty() && args->pcd.empty())
        throw InputError("scene export: give --ply OUT.ply and/or --pcd OUT.pcd");
      check_output_file(args->ply, "--ply", {".ply"});
      check_output_file(args->pcd, "--pcd", {".pcd"});
      const Scene scene = load(*args);
      PointCloud cloud = scene.cloud;
      if (args->support_frame) cloud.xyz = geometry::to_support_frame(scene.support, cloud.xyz).cast<float>();
      const auto encoding = args->ascii ? geometry::CloudEncoding::Ascii : geometry::CloudEncoding::Binary;
      for (const std::string& file : {args->ply, args->pcd}) {
        if (file.empty()) continue;
        write_atomically(file, [&](const std::filesystem::path& temporary) {
          geometry::write_point_cloud(cloud, temporary, encoding);
        });
        if (!options.quiet) spdlog::info("wrote {} points to {}", cloud.size(), file);
      }
      return kOk;
    }
    return kBadInput;
  };
}

}  // namespace gopla::app
