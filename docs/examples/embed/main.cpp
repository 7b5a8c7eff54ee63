// Embedding the gopla kernel in a program of your own.
//
//   embed_example SCENE [PIPELINE] [--instruction TEXT] [--object NAME]
//                 [--set STAGE.PARAM=VALUE]... [--json]
//
// SCENE is a tabletop scene YAML (data/demo/desk.yaml). Without PIPELINE the
// program runs the pipeline written below in kPipeline, which mixes the bundled
// example plugins with an in-process cost term defined in this file.
//
// Exit status: 0 placed, 1 runtime failure, 2 bad input or invalid pipeline.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gopla/kernel/pipeline.hpp"
#include "gopla/kernel/plugin_loader.hpp"
#include "gopla/kernel/registry.hpp"
#include "gopla/stages/cost_term.hpp"
#include "gopla/types/placement.hpp"
#include "gopla/types/request.hpp"

namespace fs = std::filesystem;

namespace {

// An in-process plugin: the same class a plugin library would hold, registered
// with Registry::add_type<T>() instead of GOPLA_PLUGIN_LIBRARY. This cost term
// prefers poses near the viewer: 0 at the front edge of the support, 1 at the back.
class NearViewerCost final : public gopla::CostTerm {
 public:
  explicit NearViewerCost(const gopla::StageConfig& /*config*/) {}

  static gopla::PluginDescriptor describe() {
    return describe_kind("near_viewer", "1.0.0",
                         "0 at the front edge of the support, 1 at the back (in-process)");
  }

  void prepare(const gopla::PlannerInputs& in, gopla::RunContext& /*ctx*/) override {
    front_ = in.detections.support_min.y();
    depth_ = in.detections.support_max.y() - front_;
    if (depth_ <= 0) throw gopla::InputError("near_viewer: the support surface has no depth");
  }

  void evaluate(const gopla::CostBatch& batch, gopla::CostOutput& out) override {
    out.cost = (batch.poses.poses.col(1) - front_) / depth_;
    if (out.gradient != nullptr) out.gradient->col(1).setConstant(1.0 / depth_);
  }

 private:
  double front_ = 0, depth_ = 1;
};

// Paths in a pipeline given as a string resolve against the current directory.
constexpr const char* kPipeline = R"(
gopla: 1
name: embedded
stages:
  - { id: detect, kind: detector, plugin: tabletop_yaml }
  - { id: translate, kind: translator, plugin: keyword }
  - { id: map, kind: mapper, plugin: grid_field, params: { gap: 0.05 } }
  - id: plan
    kind: planner
    plugin: grid_search
    costs:
      - { plugin: affordance_at_pose, weight: 500 }
      - { plugin: footprint_overlap, weight: 1000 }
      - { plugin: near_viewer, weight: 20 }
)";

struct Args {
  fs::path scene, pipeline;
  std::string instruction = "Put the mug to the right of the keyboard.";
  std::string object = "mug";
  std::vector<std::string> sets;
  bool json = false;
};

bool parse_args(int argc, char** argv, Args& args) {
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--instruction" && has_value) {
      args.instruction = argv[++i];
    } else if (a == "--object" && has_value) {
      args.object = argv[++i];
    } else if (a == "--set" && has_value) {
      args.sets.emplace_back(argv[++i]);
    } else if (a == "--json") {
      args.json = true;
    } else if (!a.empty() && a[0] == '-') {
      return false;
    } else {
      positional.push_back(a);
    }
  }
  if (positional.empty() || positional.size() > 2) return false;
  args.scene = positional[0];
  if (positional.size() == 2) args.pipeline = positional[1];
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  if (!parse_args(argc, argv, args)) {
    std::cerr << "usage: embed_example SCENE [PIPELINE] [--instruction TEXT] [--object NAME]\n"
                 "                     [--set STAGE.PARAM=VALUE]... [--json]\n";
    return 2;
  }

  // Fill the registry completely, then load pipelines: a pipeline is validated
  // against what the registry holds when it is loaded.
  gopla::Registry registry;
  try {
    registry.add_type<NearViewerCost>();

    // Plugin libraries: the built-in folder beside this executable, then
    // $GOPLA_PLUGIN_PATH, then the extra folders given here.
    gopla::PluginLoader loader(registry, [](const std::string& message) {
      std::cerr << "embed_example: warning: " << message << '\n';
    });
    std::vector<fs::path> extra;
#ifdef GOPLA_INSTALLED_PLUGIN_DIR
    if (fs::is_directory(GOPLA_INSTALLED_PLUGIN_DIR)) extra.emplace_back(GOPLA_INSTALLED_PLUGIN_DIR);
#endif
    loader.load_search_path(extra);
    std::cerr << registry.all().size() << " plugins from " << loader.loaded().size() << " libraries\n";
  } catch (const gopla::Error& e) {  // a library named explicitly failed to load
    std::cerr << "embed_example: error: " << e.what() << '\n';
    return 2;
  }

  gopla::LoadOptions load;
  for (std::size_t i = 0; i < args.sets.size(); ++i) {
    load.overrides.push_back({args.sets[i], static_cast<int>(i) + 1});  // errors point at --set:N
  }

  try {
    // Parse, validate against the registry, build the stages. Every problem
    // found is in the ValidationError, not only the first.
    gopla::Pipeline pipeline = args.pipeline.empty()
                                   ? gopla::Pipeline::load_string(registry, kPipeline, "embedded.yaml", load)
                                   : gopla::Pipeline::load_file(registry, args.pipeline, load);

    gopla::Request request;
    request.instruction = args.instruction;
    request.scene = args.scene;
    request.object = args.object;

    gopla::RunOptions run;
    run.timeout = std::chrono::seconds(10);  // the run throws CancelledError past it
    gopla::RunResult result = pipeline.run({{"request", gopla::Payload::make(request)}}, run);

    if (args.json) {
      std::cout << result.to_json().dump(2) << '\n';
      return 0;
    }
    std::cout << "pipeline " << result.pipeline << " ran in " << result.total_milliseconds << " ms\n";
    for (const auto& t : result.timings) {
      std::cout << "  " << t.id << " (" << t.kind << " " << t.plugin << "): " << t.milliseconds << " ms\n";
    }
    const gopla::Payload* payload = result.find_type(gopla::PayloadTraits<gopla::Placement>::name);
    if (payload == nullptr) {
      std::cerr << "embed_example: error: the pipeline produced no placement\n";
      return 1;
    }
    const auto& placement = payload->get<gopla::Placement>();
    const gopla::Candidate* best = placement.best();
    if (best == nullptr) {
      std::cerr << "embed_example: error: no placement (" << placement.note << ")\n";
      return 1;
    }
    std::cout << "placement: x=" << best->pose.x << " y=" << best->pose.y << " yaw=" << best->pose.yaw
              << " cost=" << best->cost << (placement.feasible ? "" : " (infeasible)") << '\n';
    for (const auto& [id, cost] : best->breakdown) std::cout << "  cost " << id << ": " << cost << '\n';
    return 0;
  } catch (const gopla::ValidationError& e) {
    for (const gopla::Diagnostic& d : e.diagnostics().items()) std::cerr << d.str() << '\n';
    std::cerr << e.diagnostics().error_count() << " error(s)\n";
    return 2;
  } catch (const gopla::InputError& e) {  // bad request, scene or parameter
    std::cerr << "embed_example: error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {  // a stage failed, or CancelledError
    std::cerr << "embed_example: error: " << e.what() << '\n';
    return 1;
  }
}
