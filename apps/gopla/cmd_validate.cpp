// gopla validate FILE... [--set ...] [--graph]: check pipelines without running them.
#include <iostream>

#include <CLI/CLI.hpp>

#include "app.hpp"

namespace gopla::app {

Command add_validate_command(CLI::App& app, const GlobalOptions& options) {
  auto* cmd = app.add_subcommand("validate", "check pipeline files; report every error as FILE:LINE:COL");
  auto files = std::make_shared<std::vector<std::string>>();
  auto sets = std::make_shared<std::vector<std::string>>();
  auto graph = std::make_shared<bool>(false);
  cmd->add_option("files", *files, "pipeline YAML files or names")->required()->check(pipeline_file());
  cmd->add_option("--set", *sets,
                  "override: STAGE.PARAM=VALUE, STAGE.plugin=NAME, STAGE.costs.COST.weight=W");
  cmd->add_flag("--graph", *graph, "print the stages, their wiring and parameters");
  return [&options, files, sets, graph]() {
    Registry registry;
    load_plugins(registry, options);
    LoadOptions load;
    load.overrides = overrides_from(*sets);
    int status = kOk;
    for (const auto& file : *files) {
      const Diagnostics diagnostics = Pipeline::validate_file(registry, file, load);
      std::cerr << diagnostics.str();
      if (diagnostics.has_errors()) {
        std::cerr << file << ": " << diagnostics.error_count() << " error(s)\n";
        status = kBadInput;
        continue;
      }
      if (!options.quiet) std::cout << file << ": ok\n";
      if (!*graph) continue;
      Pipeline pipeline = Pipeline::load_file(registry, file, load);
      std::cout << "pipeline " << pipeline.name() << "\n";
      for (const auto& s : pipeline.stages()) {
        std::cout << "  " << s.id << ": " << s.kind << " " << s.plugin << "\n";
        for (const auto& [port, from] : s.inputs) std::cout << "      " << port << " <- " << from << "\n";
        for (const auto& [name, value] : s.params.all())
          std::cout << "      " << name << " = " << value.str() << "\n";
        for (const auto& c : s.costs) std::cout << "      cost " << c << "\n";
        for (const auto& n : s.nested) {
          std::cout << "      nested " << n.slot << ": " << (n.plugin.empty() ? "none" : n.plugin) << "\n";
          for (const auto& [name, value] : n.params.all())
            std::cout << "          " << name << " = " << value.str() << "\n";
        }
      }
    }
    return status;
  };
}

}  // namespace gopla::app
