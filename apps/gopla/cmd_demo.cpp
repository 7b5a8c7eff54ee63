// gopla demo [--out DIR] [--instruction TEXT] [--object MESH|CATEGORY]: renders
// the bundled desk layout (data/demo/desk.yaml) into a scene, places an object
// on it with the offline pipeline (pipelines/gopla-offline.yaml) and writes the
// result JSON, the picture and the cloud into DIR.
#include <filesystem>
#include <memory>

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "app.hpp"
#include "gopla/geometry/layout.hpp"
#include "gopla/geometry/scene_io.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/kernel/install_paths.hpp"
#include "gopla/place/placer.hpp"
#include "output_files.hpp"
#include "place_report.hpp"

namespace gopla::app {

namespace {

namespace fs = std::filesystem;

struct DemoArgs {
  std::string out = "gopla-demo";
  std::string instruction = "Put the mug to the right of the keyboard, I am right-handed.";
  std::string object = "mug";
  std::string source;
};

// The folder holding data/ and pipelines/: --source, the current directory,
// or gopla's data folder beside its libraries (install::data_directory).
fs::path project_root(const std::string& given) {
  std::vector<fs::path> candidates;
  if (!given.empty()) candidates.emplace_back(given);
  candidates.push_back(fs::current_path());
  if (fs::path shared = install::data_directory(); !shared.empty()) candidates.push_back(shared);
  for (const fs::path& c : candidates) {
    if (fs::exists(c / "data/demo/desk.yaml") && fs::exists(c / "pipelines/gopla-offline.yaml")) return c;
  }
  throw InputError(
      "demo: cannot find data/demo/desk.yaml and pipelines/gopla-offline.yaml in the current directory "
      "nor in gopla's data folder (PREFIX/share/gopla, or GOPLA_DATA_DIR); give --source DIR");
}

}  // namespace

Command add_demo_command(CLI::App& app, const GlobalOptions& options) {
  auto* cmd =
      app.add_subcommand("demo", "render the bundled desk scene and place a mug on it (offline pipeline)");
  auto args = std::make_shared<DemoArgs>();
  cmd->add_option("--out", args->out, "folder for the scene, result.json, placement.png and placement.ply")
      ->capture_default_str();
  cmd->add_option("--instruction", args->instruction, "where to put it")->capture_default_str();
  cmd->add_option("--object", args->object, "mesh file or category")->capture_default_str();
  cmd->add_option("--source", args->source, "the gopla source tree (data/, pipelines/)");
  return [&options, args]() {
    const fs::path root = project_root(args->source);
    check_output_folder(args->out, "--out");
    const fs::path out(args->out);
    fs::create_directories(out);
    const geometry::RenderedLayout rendered =
        geometry::render_layout(geometry::read_layout(root / "data/demo/desk.yaml"));
    geometry::write_scene(rendered.scene, out / "scene");

    Registry registry;
    load_plugins(registry, options);
    Pipeline pipeline = Pipeline::load_file(registry, root / "pipelines/gopla-offline.yaml");
    Request request;
    request.scene = out / "scene";
    request.object = args->object;
    request.instruction = args->instruction;
    const PlaceResult result = place(pipeline, request);
    write_placement_outputs(result, (out / "result.json").string(), (out / "placement.png").string(),
                            (out / "placement.ply").string());
    if (!options.quiet) {
      print_placement_summary(result);
      spdlog::info("wrote {}/{{scene/, result.json, placement.png, placement.ply}}", out.string());
    }
    return result.placed() ? kOk : kInfeasible;
  };
}

}  // namespace gopla::app
