// `extends:` (pipeline_spec.hpp): a pipeline's own stages merged into those of
// the pipeline it extends, by id; cost terms by id and nested stages by slot
// inside a stage.
#include <algorithm>

#include "pipeline_merge.hpp"

namespace gopla::detail {

void set_raw_param(std::vector<RawParam>& params, RawParam param) {
  auto it =
      std::find_if(params.begin(), params.end(), [&](const RawParam& p) { return p.name == param.name; });
  if (it == params.end()) {
    params.push_back(std::move(param));
  } else {
    *it = std::move(param);
  }
}

namespace {

void merge_costs(StageSpec& base, const StageSpec& over, Diagnostics& diag) {
  for (const CostSpec& c : over.costs) {
    auto it =
        std::find_if(base.costs.begin(), base.costs.end(), [&](const CostSpec& b) { return b.id == c.id; });
    if (it == base.costs.end()) {
      if (c.remove) {
        diag.error(c.where, "cannot remove cost term '" + c.id + "': stage '" + base.id +
                                "' of the extended pipeline has no such cost term");
      } else {
        base.costs.push_back(c);
      }
      continue;
    }
    if (c.remove) {
      base.costs.erase(it);
      continue;
    }
    if (!c.plugin.empty() && c.plugin != it->plugin) {
      it->plugin = c.plugin;
      it->plugin_at = c.plugin_at;
      it->params.clear();
    }
    if (c.weight) it->weight = c.weight;
    if (c.enabled) it->enabled = c.enabled;
    for (const RawParam& p : c.params) set_raw_param(it->params, p);
  }
}

// Nested stages of an extending file over the base's, by slot: a new slot is
// added; `none`, or a slot that was none, replaces the base's; another plugin
// drops the base's params and nested stages; params merge key by key, nested
// stages likewise.
void merge_nested(std::vector<NestedSpec>& base, const std::vector<NestedSpec>& over) {
  for (const NestedSpec& n : over) {
    auto it = std::find_if(base.begin(), base.end(), [&](const NestedSpec& b) { return b.slot == n.slot; });
    if (it == base.end() || n.none || it->none) {
      // New, emptied, or filled again: what is written here replaces the base's as a whole.
      if (it == base.end()) {
        base.push_back(n);
      } else {
        *it = n;
      }
      continue;
    }
    if (!n.plugin.empty() && n.plugin != it->plugin) {
      // Another plugin: the old one's parameters and nested stages mean nothing to it.
      it->plugin = n.plugin;
      it->plugin_at = n.plugin_at;
      it->params.clear();
      it->nested.clear();
    }
    for (const RawParam& p : n.params) set_raw_param(it->params, p);
    merge_nested(it->nested, n.nested);
    it->problems.append(n.problems);
  }
}

void merge_stage(StageSpec& base, const StageSpec& over, Diagnostics& diag) {
  if (!over.kind.empty()) {
    base.kind = over.kind;
    base.kind_at = over.kind_at;
  }
  if (!over.plugin.empty() && over.plugin != base.plugin) {
    // Another plugin: the old plugin's parameters and nested stages mean
    // nothing to it. Cost terms are plugins of their own and stay (as with
    // --set STAGE.plugin=).
    base.plugin = over.plugin;
    base.plugin_at = over.plugin_at;
    base.params.clear();
    base.nested.clear();
  }
  for (const RawParam& p : over.params) set_raw_param(base.params, p);
  merge_nested(base.nested, over.nested);
  if (over.has_inputs) {
    base.has_inputs = true;
    base.inputs = over.inputs;
  }
  if (over.has_costs) {
    base.has_costs = true;
    merge_costs(base, over, diag);
  }
}

}  // namespace

void merge_extended_stages(std::vector<StageSpec>& base, const std::vector<StageSpec>& own,
                           const std::string& base_name, Diagnostics& diag) {
  for (const StageSpec& s : own) {
    auto it = std::find_if(base.begin(), base.end(), [&](const StageSpec& b) { return b.id == s.id; });
    if (it == base.end()) {
      if (s.remove) {
        diag.error(s.id_at, "cannot remove stage '" + s.id + "': '" + base_name + "' has no such stage");
      } else {
        base.push_back(s);
      }
    } else if (s.remove) {
      base.erase(it);
    } else {
      merge_stage(*it, s, diag);
    }
  }
}

}  // namespace gopla::detail
