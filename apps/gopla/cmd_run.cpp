// gopla run PIPELINE --request FILE [--instruction ... --scene ... --object ...] [--out result.json]
#include <fstream>
#include <iomanip>
#include <iostream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "app.hpp"
#include "gopla/types/placement.hpp"
#include "gopla/types/request.hpp"
#include "output_files.hpp"

namespace gopla::app {

namespace {
struct RunArgs {
  std::string pipeline, request_file, instruction, scene, object, out;
  std::vector<std::string> sets;
  long timeout_ms = 0;
};

void print_summary(const RunResult& result) {
  std::cerr << "pipeline " << result.pipeline << " ran in " << std::fixed << std::setprecision(1)
            << result.total_milliseconds << " ms\n";
  for (const auto& t : result.timings) {
    std::cerr << "  " << std::left << std::setw(12) << t.id << std::setw(12) << t.kind << std::setw(20)
              << t.plugin << std::right << std::setw(9) << std::setprecision(2) << t.milliseconds << " ms\n";
  }
  if (const Payload* p = result.find_type(PayloadTraits<Placement>::name)) {
    const auto& placement = p->get<Placement>();
    if (const auto* best = placement.best()) {
      std::cerr << "placement: x=" << std::setprecision(3) << best->pose.x << " y=" << best->pose.y
                << " yaw=" << best->pose.yaw << " cost=" << best->cost
                << (placement.feasible ? "" : " (infeasible)") << "\n";
    } else {
      std::cerr << "placement: none (" << placement.note << ")\n";
    }
  }
}
}  // namespace

Command add_run_command(CLI::App& app, const GlobalOptions& options) {
  auto* cmd = app.add_subcommand("run", "run a pipeline on a request; print the result as JSON");
  auto args = std::make_shared<RunArgs>();
  cmd->add_option("pipeline", args->pipeline, "pipeline YAML file or name")
      ->required()
      ->check(pipeline_file());
  cmd->add_option("--request", args->request_file, "request YAML (instruction, scene, object, options)");
  cmd->add_option("--instruction", args->instruction, "instruction (overrides the request file's)");
  cmd->add_option("--scene", args->scene, "scene path (overrides the request file's)");
  cmd->add_option("--object", args->object, "object to place: mesh file or category (overrides)");
  cmd->add_option("--set", args->sets,
                  "override: STAGE.PARAM=VALUE, STAGE.plugin=NAME, STAGE.costs.COST.weight=W");
  cmd->add_option("--out", args->out, "write the result JSON to FILE instead of standard output");
  add_timeout_option(cmd, args->timeout_ms, "the run");
  return [&options, args]() {
    Request request;
    if (!args->request_file.empty()) request = read_request(args->request_file);
    if (!args->instruction.empty()) request.instruction = args->instruction;
    if (!args->scene.empty()) request.scene = args->scene;
    if (!args->object.empty()) request.object = args->object;
    check_output_file(args->out, "--out");

    Registry registry;
    load_plugins(registry, options);
    LoadOptions load;
    load.overrides = overrides_from(args->sets);
    Pipeline pipeline = Pipeline::load_file(registry, args->pipeline, load);
    RunOptions run;
    if (args->timeout_ms > 0) run.timeout = std::chrono::milliseconds(args->timeout_ms);
    RunResult result = pipeline.run({{"request", Payload::make(request)}}, run);

    const std::string text =
        result.to_json().dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
    if (args->out.empty()) {
      std::cout << text;
    } else {
      write_text_atomically(args->out, text);
    }
    if (!options.quiet) print_summary(result);
    return kOk;
  };
}

}  // namespace gopla::app
