// gopla arrange --pipeline P --scene DIR|PCD --plan arrange.yaml [--out DIR] [--viz PNG]
//               [--objects FILE] [--set ...] [--timeout-ms MS]
// Places the plan's objects one after another, each inserted into the scene
// before the next (gopla/place/arrange.hpp). With --out DIR: DIR/arrangement.json,
// DIR/steps/NN-ID/{result.json, scene/} and DIR/final-scene/; without it the
// arrangement JSON goes to standard output and no file is written (the steps'
// scenes stay in memory).
// Exit status: 0 every step placed, 3 some step not placed, 2 bad input, 1 failure.
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "app.hpp"
#include "arrange_report.hpp"
#include "gopla/place/arrange.hpp"
#include "output_files.hpp"

namespace gopla::app {

namespace {

struct ArrangeArgs {
  std::string pipeline, scene, plan, out, viz, objects;
  std::vector<std::string> sets;
  long timeout_ms = 0;
};

void write_json(const nlohmann::json& j, const std::filesystem::path& file) {
  write_text_atomically(file, j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

}  // namespace

Command add_arrange_command(CLI::App& app, const GlobalOptions& options) {
  auto* cmd = app.add_subcommand(
      "arrange", "place several objects one after another (each inserted into the scene before the next)");
  auto args = std::make_shared<ArrangeArgs>();
  cmd->add_option("--pipeline", args->pipeline,
                  "pipeline YAML or name (e.g. pipelines/gopla-offline.yaml, gopla-offline)")
      ->required()
      ->check(pipeline_file());
  cmd->add_option("--scene", args->scene, "scene directory or organized PCD file")->required();
  cmd->add_option("--plan", args->plan, "arrangement YAML: steps of {object, instruction, id}")->required();
  cmd->add_option("--out", args->out,
                  "folder for arrangement.json, each step's result.json and scene, and the final scene");
  cmd->add_option("--viz", args->viz,
                  "draw the final arrangement (objects outlined and numbered) into a PNG");
  cmd->add_option("--objects", args->objects, "class names of the scene's instances (objects.yaml layout)");
  cmd->add_option("--set", args->sets,
                  "override: STAGE.PARAM=VALUE, STAGE.plugin=NAME, STAGE.costs.COST.weight=W");
  add_timeout_option(cmd, args->timeout_ms, "a step");
  return [&options, args]() {
    check_output_folder(args->out, "--out");
    check_output_file(args->viz, "--viz", {".png", ".jpg", ".jpeg", ".bmp"});
    const ArrangePlan plan = read_arrange_plan(args->plan);
    Registry registry;
    load_plugins(registry, options);
    LoadOptions load;
    load.overrides = overrides_from(args->sets);
    Pipeline pipeline = Pipeline::load_file(registry, args->pipeline, load);

    ArrangeOptions arrange_options;
    arrange_options.work_dir = args->out;  // empty: the steps' scenes stay in memory
    arrange_options.objects = args->objects;
    if (args->timeout_ms > 0) arrange_options.run.timeout = std::chrono::milliseconds(args->timeout_ms);
    const ArrangeResult result = arrange(pipeline, args->scene, plan, arrange_options);

    if (args->out.empty()) {
      std::cout << result.to_json().dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    } else {
      for (const ArrangedStep& s : result.steps) {
        std::filesystem::create_directories(s.folder);
        write_json(s.result.to_json(), s.folder / "result.json");
      }
      write_json(result.to_json(), std::filesystem::path(args->out) / "arrangement.json");
    }
    if (!args->viz.empty()) write_arrangement_image(result, args->viz);
    if (!options.quiet) print_arrangement_summary(result);
    return result.complete() ? kOk : kInfeasible;
  };
}

}  // namespace gopla::app
