// gopla schema [--out FILE]: the JSON Schema of pipeline YAML for the registered plugins.
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "app.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/kernel/schema.hpp"
#include "output_files.hpp"

namespace gopla::app {

Command add_schema_command(CLI::App& app, const GlobalOptions& options) {
  auto* cmd =
      app.add_subcommand("schema", "print the JSON Schema of pipeline YAML (from the plugin descriptors)");
  auto out = std::make_shared<std::string>();
  cmd->add_option("--out", *out, "write to FILE instead of standard output");
  return [&options, out]() {
    check_output_file(*out, "--out");
    Registry registry;
    load_plugins(registry, options);
    const std::string text = pipeline_schema(registry).dump(2) + "\n";
    if (out->empty()) {
      std::cout << text;
      return kOk;
    }
    write_text_atomically(*out, text);
    return kOk;
  };
}

}  // namespace gopla::app
