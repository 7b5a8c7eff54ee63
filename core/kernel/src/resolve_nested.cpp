// Nested stages (NestedSlot, NestedSpec): the slots a plugin declares, each
// filled from what is written under its name on the stage, else from its
// default; the plugin is found in the registry and its parameters typed like
// a stage's, so that they fail at their place in the file.
#include <algorithm>

#include "resolved_pipeline.hpp"
#include "suggestions.hpp"

namespace gopla::detail {

namespace {

// Deeper than any real pipeline: stops a default that nests its own plugin.
constexpr int kMaxDepth = 8;

// A key of a stage (or nested stage) that is neither a field nor a slot of its plugin.
void report_unknown(const NestedSpec& n, const PluginDescriptor& d, const std::string& what, bool stage_level,
                    Diagnostics& diagnostics) {
  std::vector<std::string> fields;
  if (stage_level) {
    fields.assign(kStageFields.begin(), kStageFields.end());
  } else {
    fields.assign(kNestedFields.begin(), kNestedFields.end());
  }
  std::vector<std::string> slots;
  for (const NestedSlot& slot : d.nested) slots.push_back(slot.name);
  std::vector<std::string> candidates = fields;
  candidates.insert(candidates.end(), slots.begin(), slots.end());
  diagnostics.error(
      n.where, "unknown field '" + n.slot + "' in " + what + " (expected one of: " + join(fields) +
                   (slots.empty() ? "" : "; nested stages of plugin '" + d.name + "': " + join(slots)) + ")" +
                   suggestion(n.slot, candidates));
}

// The kind of a registered plugin `name` when it is not of `kind` (and none of `kind` has that name).
std::string other_kind(const Registry& registry, const std::string& name, const std::string& kind) {
  if (registry.find(kind, name) != nullptr) return {};
  for (const std::string& k : registry.kinds())
    if (registry.find(k, name) != nullptr) return k;
  return {};
}

}  // namespace

std::vector<ResolvedNested> resolve_nested(const std::vector<NestedSpec>& written, const PluginDescriptor& d,
                                           const std::string& stage_owner, const std::string& prefix,
                                           const std::string& what, const SourceLocation& owner_at,
                                           const Registry& registry, Diagnostics& diagnostics, int depth) {
  const bool stage_level = prefix.empty();
  for (const NestedSpec& n : written)
    if (d.find_nested(n.slot) == nullptr) report_unknown(n, d, what, stage_level, diagnostics);

  std::vector<ResolvedNested> out;
  for (const NestedSlot& slot : d.nested) {
    const auto it = std::find_if(written.begin(), written.end(),
                                 [&](const NestedSpec& w) { return w.slot == slot.name; });
    const NestedSpec* n = it == written.end() ? nullptr : &*it;
    const std::string path = prefix + slot.name;
    const std::string owner = stage_owner + " nested stage '" + path + "'";
    ResolvedNested r;
    r.slot = slot.name;
    r.where = n != nullptr ? n->where : owner_at;
    if (n != nullptr) diagnostics.append(n->problems);
    const std::string plugin = n != nullptr && !n->plugin.empty() ? n->plugin : slot.default_plugin;
    if ((n != nullptr && n->none) || (n == nullptr && plugin.empty())) {
      out.push_back(std::move(r));  // empty: `SLOT: none`, or no default
      continue;
    }
    if (plugin.empty()) {
      diagnostics.error(r.where,
                        owner + ": the slot has no default plugin; name one with 'plugin:' (registered " +
                            slot.kind + " plugins: " + join(plugin_names(registry, slot.kind)) + ")");
      out.push_back(std::move(r));
      continue;
    }
    if (depth >= kMaxDepth) {
      diagnostics.error(r.where, owner + ": nested stages go deeper than " + std::to_string(kMaxDepth) +
                                     " levels (does a slot's default nest its own plugin?)");
      out.push_back(std::move(r));
      continue;
    }
    if (n == nullptr && registry.find(slot.kind, plugin) == nullptr) {
      // A default that is not installed leaves the slot empty: the plugin may do without it.
      diagnostics.warning(r.where, owner + ": the default " + slot.kind + " plugin '" + plugin +
                                       "' is not registered; the slot stays empty (" + slot.name +
                                       ": none says so, " + slot.name + ": PLUGIN names another)");
      out.push_back(std::move(r));
      continue;
    }
    const SourceLocation plugin_at = n != nullptr && n->plugin_at.known() ? n->plugin_at : r.where;
    if (const std::string other = other_kind(registry, plugin, slot.kind); !other.empty()) {
      diagnostics.error(plugin_at, owner + ": '" + plugin + "' is a plugin of kind " + other +
                                       ", the slot takes kind " + slot.kind + " (registered " + slot.kind +
                                       " plugins: " + join(plugin_names(registry, slot.kind)) + ")");
      out.push_back(std::move(r));
      continue;
    }
    r.plugin = find_plugin(registry, slot.kind, plugin, owner, plugin_at, diagnostics);
    if (r.plugin != nullptr) {
      static const std::vector<RawParam> kNoParams;
      static const std::vector<NestedSpec> kNoNested;
      r.params = convert_params(n != nullptr ? n->params : kNoParams, r.plugin->descriptor, owner, r.where,
                                diagnostics);
      r.nested =
          resolve_nested(n != nullptr ? n->nested : kNoNested, r.plugin->descriptor, stage_owner, path + ".",
                         "nested stage '" + path + "'", r.where, registry, diagnostics, depth + 1);
    }
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace gopla::detail
