// `--set STAGE.PARAM=VALUE` overrides of a parsed pipeline (pipeline_spec.hpp),
// of its cost terms and of its nested stages.
#include <algorithm>

#include <yaml-cpp/yaml.h>

#include "pipeline_merge.hpp"

namespace gopla {

namespace fs = std::filesystem;

namespace {

// Positions inside an override's VALUE are relative to VALUE (line 1); make
// them point into the override itself: --set:INDEX:COLUMN.
void relocate_override(RawValue& value, int index, int offset) {
  value.where = {"--set", index, std::max(value.where.column, 1) + offset};
  for (RawValue& item : value.items) relocate_override(item, index, offset);
  for (auto& entry : value.entries) relocate_override(entry.second, index, offset);
}

}  // namespace

void apply_overrides(PipelineSpec& spec, const std::vector<Override>& overrides, Diagnostics& diagnostics) {
  for (const Override& o : overrides) {
    const auto eq = o.text.find('=');
    SourceLocation where{"--set", o.index, 1};
    if (eq == std::string::npos || eq == 0) {
      diagnostics.error(where, "'" + o.text + "' is not STAGE.PARAM=VALUE");
      continue;
    }
    std::vector<std::string> path;
    {
      std::string key = o.text.substr(0, eq);
      std::size_t start = 0;
      while (true) {
        const auto dot = key.find('.', start);
        path.push_back(key.substr(start, dot - start));
        if (dot == std::string::npos) break;
        start = dot + 1;
      }
    }
    const bool cost_path = path.size() == 4 && path[1] == "costs";
    const bool nested_path = path.size() >= 3 && path[1] != "costs";  // STAGE.SLOT[.SLOT...].FIELD
    if (!(path.size() == 2 || cost_path || nested_path) ||
        std::any_of(path.begin(), path.end(), [](const std::string& s) { return s.empty(); })) {
      std::string message = "'";
      message += o.text.substr(0, eq) +
                 "' is not STAGE.PARAM, STAGE.plugin, STAGE.costs.COST.FIELD or STAGE.SLOT.FIELD";
      diagnostics.error(where, message);
      continue;
    }
    const std::string value_text = o.text.substr(eq + 1);
    RawValue value;
    value.where = {"--set", o.index, static_cast<int>(eq) + 2};
    value.base_dir = fs::current_path();
    try {
      YAML::Node node = YAML::Load(value_text);
      value = detail::raw_value(node, diagnostics, "--set", value.base_dir);
      relocate_override(value, o.index, static_cast<int>(eq) + 1);
      if (value_text.empty()) {
        value.form = RawValue::Form::Scalar;
        value.scalar.clear();
      }
    } catch (const YAML::Exception& e) {
      diagnostics.error(value.where, "invalid value '" + value_text + "': " + e.msg);
      continue;
    }

    auto stage = std::find_if(spec.stages.begin(), spec.stages.end(),
                              [&](const StageSpec& s) { return s.id == path[0]; });
    if (stage == spec.stages.end()) {
      std::string ids;
      for (const auto& s : spec.stages) ids += (ids.empty() ? "" : ", ") + s.id;
      diagnostics.error(where, "no stage '" + path[0] + "' (stages: " + ids + ")");
      continue;
    }
    auto set_param = [&](std::vector<RawParam>& params, const std::string& name) {
      detail::set_raw_param(params, RawParam{name, where, value});
    };
    auto plugin_name = [&](std::string& target, SourceLocation& target_at) -> bool {
      if (value.form != RawValue::Form::Scalar || value.scalar.empty()) {
        diagnostics.error(value.where, "a plugin name must be a non-empty string");
        return false;
      }
      const bool changed = target != value.scalar;
      target = value.scalar;
      target_at = value.where;
      return changed;
    };
    if (nested_path) {
      // The nested stage of each slot on the way, added when not written (its default plugin).
      std::vector<NestedSpec>* level = &stage->nested;
      NestedSpec* n = nullptr;
      for (std::size_t k = 1; k + 1 < path.size(); ++k) {
        auto it = std::find_if(level->begin(), level->end(),
                               [&](const NestedSpec& x) { return x.slot == path[k]; });
        if (it == level->end()) {
          NestedSpec added;
          added.slot = path[k];
          added.where = where;
          level->push_back(std::move(added));
          it = std::prev(level->end());
        }
        n = &*it;
        level = &n->nested;
      }
      if (path.back() == "plugin") {
        std::string name;
        SourceLocation name_at;
        if (!plugin_name(name, name_at)) continue;
        if (name == "none") {
          *n = NestedSpec{n->slot, n->where, true, {}, name_at, {}, {}, {}};
        } else if (n->none || name != n->plugin) {
          *n = NestedSpec{n->slot, n->where, false, name, name_at, {}, {}, {}};
        }
      } else {
        n->none = false;  // a parameter for the slot: its default plugin, unless one is named
        set_param(n->params, path.back());
      }
      continue;
    }
    if (!cost_path) {
      if (path[1] == "plugin") {
        if (plugin_name(stage->plugin, stage->plugin_at)) stage->params.clear();
      } else {
        set_param(stage->params, path[1]);
      }
      continue;
    }
    auto cost = std::find_if(stage->costs.begin(), stage->costs.end(),
                             [&](const CostSpec& c) { return c.id == path[2]; });
    if (cost == stage->costs.end()) {
      if (path[3] != "plugin") {
        std::string ids;
        for (const auto& c : stage->costs) ids += (ids.empty() ? "" : ", ") + c.id;
        diagnostics.error(where, "stage '" + stage->id + "' has no cost term '" + path[2] +
                                     "' (cost terms: " + (ids.empty() ? "none" : ids) + "); add one with " +
                                     path[0] + ".costs." + path[2] + ".plugin=NAME");
        continue;
      }
      CostSpec added;
      added.id = path[2];
      added.where = where;
      stage->costs.push_back(added);
      stage->has_costs = true;
      cost = std::prev(stage->costs.end());
    }
    if (path[3] == "plugin") {
      if (plugin_name(cost->plugin, cost->plugin_at)) cost->params.clear();
    } else if (path[3] == "weight") {
      cost->weight = value;
    } else if (path[3] == "enabled") {
      cost->enabled = value;
    } else {
      set_param(cost->params, path[3]);
    }
  }
}

}  // namespace gopla
