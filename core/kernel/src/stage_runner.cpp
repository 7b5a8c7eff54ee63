#include "gopla/kernel/stage_runner.hpp"

#include <sstream>

#include <yaml-cpp/yaml.h>

namespace gopla {

RunResult run_single_stage(const Registry& registry, const std::string& stage_yaml, const RunInputs& inputs,
                           const RunOptions& options) {
  YAML::Node stage;
  try {
    stage = YAML::Load(stage_yaml);
  } catch (const YAML::Exception& e) {
    throw InputError("<stage>:" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                     ": error: invalid YAML: " + e.msg);
  }
  if (!stage.IsMap()) throw InputError("<stage>:1:1: error: a stage must be a map (kind, plugin, params)");
  if (!stage["id"]) stage["id"] = "stage";
  YAML::Node root;
  root["gopla"] = 1;
  root["name"] = "single-stage";
  root["stages"].push_back(stage);
  std::ostringstream yaml;
  yaml << root;

  LoadOptions load;
  for (const auto& [name, payload] : inputs) {
    load.sources.push_back({name, std::string(payload.type()), false, "single-stage input"});
  }
  Pipeline pipeline = Pipeline::load_string(registry, yaml.str(), "<stage>", load);
  return pipeline.run(inputs, options);
}

}  // namespace gopla
