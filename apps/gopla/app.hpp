// Shared state and helpers of the `gopla` subcommands.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "gopla/kernel/pipeline.hpp"
#include "gopla/kernel/registry.hpp"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace gopla::app {

// Exit statuses of the command (contract).
inline constexpr int kOk = 0;
inline constexpr int kRuntimeFailure = 1;
inline constexpr int kBadInput = 2;
inline constexpr int kInfeasible = 3;  // well-formed, but no placement exists in this scene

// The footer of every command's --help.
inline constexpr const char* kExitCodesHelp =
    "Exit status: 0 done; 2 bad input the message names (a file and line, a path, an option, a\n"
    "parameter: yours to fix); 3 not feasible (a well-formed request that this scene cannot meet,\n"
    "with a reason such as anchor_not_found or no_free_space); 130 interrupted (Ctrl-C; gopla train\n"
    "saves a resumable state first); 1 anything else: a gopla bug, please report it.";

struct GlobalOptions {
  std::vector<std::string> plugin_paths;  // --plugin-path
  bool verbose = false;
  bool quiet = false;
  std::vector<std::string> argv;  // the command line as typed (gopla train records it)
};

// Loads the registry from the search path; warnings go to stderr unless quiet.
void load_plugins(Registry& registry, const GlobalOptions& options);

// `--set` strings as kernel overrides, numbered from 1.
std::vector<Override> overrides_from(const std::vector<std::string>& sets);

// --timeout-ms MS (0: no timeout; at most 30 days, kMaxTimeoutMs), checked by CLI11.
inline constexpr long kMaxTimeoutMs = 30L * 24 * 3600 * 1000;
CLI::Option* add_timeout_option(CLI::App* command, long& timeout_ms, const std::string& what);

// A pipeline YAML file, or a pipeline's name ("gopla-offline",
// "ablations/offline_no_collision") found in gopla's data folder; the option's value
// becomes the file's path.
CLI::Validator pipeline_file();

// A subcommand: registers its options on `app` and returns the function that runs it.
using Command = std::function<int()>;
Command add_plugins_command(CLI::App& app, const GlobalOptions& options);
Command add_schema_command(CLI::App& app, const GlobalOptions& options);
Command add_validate_command(CLI::App& app, const GlobalOptions& options);
Command add_run_command(CLI::App& app, const GlobalOptions& options);
Command add_place_command(CLI::App& app, const GlobalOptions& options);
Command add_arrange_command(CLI::App& app, const GlobalOptions& options);
Command add_demo_command(CLI::App& app, const GlobalOptions& options);
Command add_mesh_command(CLI::App& app, const GlobalOptions& options);
Command add_scene_command(CLI::App& app, const GlobalOptions& options);
Command add_datagen_command(CLI::App& app, const GlobalOptions& options);
Command add_dataset_command(CLI::App& app, const GlobalOptions& options);
Command add_bench_command(CLI::App& app, const GlobalOptions& options);
// cmd_train.cpp, or cmd_train_none.cpp in a build without libtorch.
Command add_train_command(CLI::App& app, const GlobalOptions& options);

}  // namespace gopla::app
