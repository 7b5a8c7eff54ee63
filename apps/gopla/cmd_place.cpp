// gopla place --pipeline P --scene DIR|PCD --object MESH|CATEGORY --instruction TEXT
//             [--objects FILE] [--out result.json] [--viz viz.png] [--ply scene.ply] [--set ...]
//             [--reference REF_SCENE]   (Request::reference: a reference arrangement to copy; the
//                                        pipeline's translator reads it instead of, or with, the instruction)
// Exit status: 0 placed, 3 no feasible placement (the result says why), 2 bad input, 1 failure.
#include <filesystem>

#include <CLI/CLI.hpp>

#include "app.hpp"
#include "gopla/place/placer.hpp"
#include "output_files.hpp"
#include "place_report.hpp"

namespace gopla::app {

namespace {

struct PlaceArgs {
  std::string pipeline, request_file, scene, object, instruction, objects, out, viz, ply, reference;
  std::vector<std::string> sets;
  long timeout_ms = 0;
};

}  // namespace

Command add_place_command(CLI::App& app, const GlobalOptions& options) {
  auto* cmd = app.add_subcommand(
      "place", "place an object in an RGB-D scene as an instruction says; print the result JSON");
  auto args = std::make_shared<PlaceArgs>();
  cmd->add_option("--pipeline", args->pipeline,
                  "pipeline YAML or name (e.g. pipelines/gopla-offline.yaml, gopla-offline)")
      ->required()
      ->check(pipeline_file());
  cmd->add_option("--request", args->request_file,
                  "request YAML to start from (the options below override it)");
  cmd->add_option("--scene", args->scene, "scene directory or organized PCD file");
  cmd->add_option("--object", args->object,
                  "object to place: a mesh file or a category of the procedural library");
  cmd->add_option("--instruction", args->instruction, "where to put it, in English");
  cmd->add_option("--objects", args->objects, "class names of the scene's instances (objects.yaml layout)");
  cmd->add_option("--out", args->out, "write the result JSON to FILE (instead of standard output)");
  cmd->add_option("--viz", args->viz,
                  "draw detections, plans, affordance, candidates and the pose into a PNG");
  cmd->add_option("--ply", args->ply, "write the scene with affordance colours and the placed object as PLY");
  cmd->add_option("--set", args->sets,
                  "override: STAGE.PARAM=VALUE, STAGE.plugin=NAME, STAGE.costs.COST.weight=W");
  add_timeout_option(cmd, args->timeout_ms, "the placement");
  cmd->add_option(
         "--reference", args->reference,
         "copy the arrangement of a reference scene (a generated sample folder, a folder with "
         "layout.yaml, or a layout YAML; for the LLM translator also an image): the request's reference, "
         "which the translator reads instead of the instruction")
      ->check(CLI::ExistingPath);
  return [&options, args]() {
    Request request;
    if (!args->request_file.empty()) request = read_request(args->request_file);
    if (!args->scene.empty()) request.scene = args->scene;
    if (!args->object.empty()) request.object = args->object;
    if (!args->instruction.empty()) request.instruction = args->instruction;
    if (!args->objects.empty()) request.objects = args->objects;
    // Absolute, as the translators name it in their plans' rationale.
    if (!args->reference.empty())
      request.reference = std::filesystem::absolute(args->reference).lexically_normal();
    if (request.scene.empty()) throw InputError("place: no scene (--scene DIR|PCD)");
    if (request.object.empty()) throw InputError("place: no object (--object MESH|CATEGORY)");
    if (request.instruction.empty() && request.reference.empty())
      throw InputError("place: no instruction (--instruction TEXT, or --reference REF_SCENE)");
    // Outputs first: a bad path should fail before the work.
    check_output_file(args->out, "--out");
    check_output_file(args->viz, "--viz", {".png", ".jpg", ".jpeg", ".bmp"});
    check_output_file(args->ply, "--ply", {".ply"});

    Registry registry;
    load_plugins(registry, options);
    LoadOptions load;
    load.overrides = overrides_from(args->sets);
    Pipeline pipeline = Pipeline::load_file(registry, args->pipeline, load);
    RunOptions run;
    if (args->timeout_ms > 0) run.timeout = std::chrono::milliseconds(args->timeout_ms);
    const PlaceResult result = place(pipeline, request, run);

    write_placement_outputs(result, args->out, args->viz, args->ply);
    if (!options.quiet) print_placement_summary(result);
    return result.placed() ? kOk : kInfeasible;
  };
}

}  // namespace gopla::app
