// gopla plugins [--json] [--kind KIND]: what the registry holds.
#include <iostream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "app.hpp"
#include "gopla/kernel/schema.hpp"

namespace gopla::app {

Command add_plugins_command(CLI::App& app, const GlobalOptions& options) {
  auto* cmd = app.add_subcommand("plugins", "list the registered plugins and their parameters");
  auto json = std::make_shared<bool>(false);
  auto kind = std::make_shared<std::string>();
  cmd->add_flag("--json", *json, "print a JSON array (name, kind, version, library, params, ...)");
  cmd->add_option("--kind", *kind, "only this kind (detector, translator, mapper, planner, cost, ...)");
  return [&options, json, kind]() {
    Registry registry;
    load_plugins(registry, options);
    nlohmann::json all = describe_plugins(registry);
    nlohmann::json selected = nlohmann::json::array();
    for (const auto& p : all) {
      if (kind->empty() || p["kind"] == *kind) selected.push_back(p);
    }
    if (*json) {
      std::cout << selected.dump(2) << '\n';
      return kOk;
    }
    std::string current_kind;
    for (const auto& p : selected) {
      if (p["kind"] != current_kind) {
        current_kind = p["kind"];
        std::cout << (current_kind == "cost" ? "cost terms" : current_kind + "s") << ":\n";
      }
      std::cout << "  " << p["name"].get<std::string>() << " " << p["version"].get<std::string>() << " — "
                << p["doc"].get<std::string>() << "\n";
      for (const auto& param : p["params"]) {
        std::cout << "      " << param["name"].get<std::string>() << ": "
                  << param["type_text"].get<std::string>();
        if (param.contains("default")) std::cout << " = " << param["default"].dump();
        if (param["required"].get<bool>()) std::cout << " (required)";
        std::cout << "  " << param["doc"].get<std::string>() << "\n";
      }
      for (const auto& slot : p["nested"]) {
        std::cout << "      " << slot["name"].get<std::string>() << ": nested "
                  << slot["kind"].get<std::string>() << " = "
                  << (slot.contains("default") ? slot["default"].get<std::string>() : "none") << "  "
                  << slot["doc"].get<std::string>() << "\n";
      }
      std::cout << "      from " << p["library"].get<std::string>() << "\n";
    }
    if (selected.empty())
      std::cout << "no plugins found (search path: built-in folder, GOPLA_PLUGIN_PATH, --plugin-path)\n";
    return kOk;
  };
}

}  // namespace gopla::app
