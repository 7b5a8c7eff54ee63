// gopla: the command line. One binary, one subcommand per job.
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "app.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/place/placer.hpp"

#ifndef GOPLA_VERSION
#define GOPLA_VERSION "0.0.0"
#endif

int main(int argc, char** argv) {
  using namespace gopla::app;
  CLI::App app{"gopla: place an object where a person wants it and where it physically fits"};
  app.set_version_flag("--version", std::string("gopla ") + GOPLA_VERSION);
  app.require_subcommand(1);
  app.fallthrough();  // global options may follow the subcommand
  GlobalOptions options;
  options.argv.assign(argv, argv + argc);
  app.add_option("--plugin-path", options.plugin_paths,
                 "extra plugin folder or library (after the built-in folder and GOPLA_PLUGIN_PATH)")
      ->type_name("PATH");
  app.add_flag("-v,--verbose", options.verbose, "log more");
  app.add_flag("-q,--quiet", options.quiet, "print only errors");

  std::map<const CLI::App*, Command> commands;
  auto add = [&](Command (*adder)(CLI::App&, const GlobalOptions&)) {
    const std::size_t before = app.get_subcommands({}).size();
    Command run = adder(app, options);
    commands[app.get_subcommands({})[before]] = std::move(run);
  };
  add(&add_plugins_command);
  add(&add_schema_command);
  add(&add_validate_command);
  add(&add_run_command);
  add(&add_place_command);
  add(&add_arrange_command);
  add(&add_demo_command);
  add(&add_mesh_command);
  add(&add_scene_command);
  add(&add_datagen_command);
  add(&add_dataset_command);
  add(&add_bench_command);
  add(&add_train_command);

  // Every command's --help ends with what its exit status means.
  const std::function<void(CLI::App*)> add_exit_codes = [&](CLI::App* command) {
    command->footer(kExitCodesHelp);
    for (CLI::App* sub : command->get_subcommands({})) add_exit_codes(sub);
  };
  add_exit_codes(&app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kOk : kBadInput;
  }
  gopla::tune_allocator_for_placement();
  // Logs go to stderr: stdout carries the results (JSON, listings).
  spdlog::set_default_logger(spdlog::stderr_color_mt("gopla"));
  spdlog::set_level(options.verbose ? spdlog::level::debug
                    : options.quiet ? spdlog::level::err
                                    : spdlog::level::info);
  spdlog::set_pattern("gopla: %^%l%$: %v");

  try {
    for (const auto* sub : app.get_subcommands()) return commands.at(sub)();
  } catch (const gopla::ValidationError& e) {
    std::cerr << e.diagnostics().str();
    return kBadInput;
  } catch (const gopla::InputError& e) {
    std::cerr << "gopla: error: " << e.what() << '\n';
    return kBadInput;
  } catch (const gopla::InfeasibleError& e) {
    std::cerr << "gopla: not feasible (" << e.reason() << "): " << e.what() << '\n';
    return kInfeasible;
  } catch (const std::filesystem::filesystem_error& e) {
    // A path the user gave that cannot be read or written (permissions, a
    // full disk): theirs to fix, said without the library's wording.
    std::cerr << "gopla: error: " << e.path1().string() << ": " << e.code().message() << '\n';
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "gopla: error: " << e.what() << '\n';
    return kRuntimeFailure;
  }
  return kOk;
}
