// Semantic validation of a PipelineSpec against the registry.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "resolved_pipeline.hpp"
#include "suggestions.hpp"

namespace gopla::detail {

namespace fs = std::filesystem;

Params convert_params(const std::vector<RawParam>& raw, const PluginDescriptor& d, const std::string& owner,
                      const SourceLocation& owner_at, Diagnostics& diagnostics) {
  Params params;
  std::vector<std::string> names;
  for (const auto& spec : d.params) names.push_back(spec.name);
  for (const RawParam& r : raw) {
    const ParamSpec* spec = d.find_param(r.name);
    if (spec == nullptr && d.find_nested(r.name) != nullptr) {
      // Written as a parameter (as `fallback` of openai once was), it belongs on the stage.
      diagnostics.error(r.key_at, owner + ": '" + r.name + "' of plugin '" + d.name +
                                      "' is a nested stage, not a parameter: write it beside 'params' (" +
                                      r.name + ": PLUGIN, " + r.name + ": none or " + r.name +
                                      ": { plugin: PLUGIN, params: {...} }), or --set STAGE." + r.name +
                                      ".plugin=PLUGIN");
      continue;
    }
    if (spec == nullptr) {
      diagnostics.error(r.key_at, owner + ": plugin '" + d.name + "' has no parameter '" + r.name + "'" +
                                      suggestion(r.name, names) + " (parameters: " + join(names) + ")");
      continue;
    }
    Value v;
    if (convert_value(r.value, *spec, owner, v, diagnostics)) params.set(r.name, std::move(v));
  }
  for (const ParamSpec& spec : d.params) {
    const bool given =
        std::any_of(raw.begin(), raw.end(), [&](const RawParam& r) { return r.name == spec.name; });
    if (given) continue;
    if (spec.required) {
      diagnostics.error(owner_at, owner + ": missing required parameter '" + spec.name + "' (" +
                                      spec.type_text() + ": " + spec.doc + ")");
    } else if (spec.default_value) {
      params.set(spec.name, *spec.default_value);
    }
  }
  return params;
}

std::vector<std::string> plugin_names(const Registry& registry, const std::string& kind) {
  std::vector<std::string> names;
  for (const auto* p : registry.of_kind(kind)) names.push_back(p->descriptor.name);
  return names;
}

const RegisteredPlugin* find_plugin(const Registry& registry, const std::string& kind,
                                    const std::string& name, const std::string& owner,
                                    const SourceLocation& where, Diagnostics& diagnostics) {
  if (const auto* p = registry.find(kind, name)) return p;
  const auto names = plugin_names(registry, kind);
  diagnostics.error(where, owner + ": unknown " + kind + " plugin '" + name + "'" + suggestion(name, names) +
                               " (registered " + kind + " plugins: " + join(names) + ")");
  return nullptr;
}

namespace {

std::vector<ResolvedCost> resolve_costs(const StageSpec& s, const Registry& registry,
                                        Diagnostics& diagnostics) {
  std::vector<ResolvedCost> out;
  std::set<std::string> ids;
  for (const CostSpec& c : s.costs) {
    const std::string owner = "stage '" + s.id + "' cost '" + c.id + "'";
    if (!ids.insert(c.id).second) {
      diagnostics.error(c.where, "stage '" + s.id + "': duplicate cost term id '" + c.id +
                                     "' (give the second one an 'id')");
      continue;
    }
    if (c.remove) continue;
    if (c.plugin.empty()) {
      diagnostics.error(c.where, owner + ": needs a 'plugin'");
      continue;
    }
    const auto* plugin = find_plugin(registry, kCostKind, c.plugin, owner,
                                     c.plugin_at.known() ? c.plugin_at : c.where, diagnostics);
    ResolvedCost rc;
    rc.id = c.id;
    rc.where = c.where;
    rc.plugin = plugin;
    if (c.weight) {
      Value v;
      ParamSpec weight = ParamSpec::real("weight").at_least(0.0);
      if (convert_value(*c.weight, weight, owner, v, diagnostics)) {
        rc.weight = std::get<double>(v.data);
        if (!std::isfinite(rc.weight)) {
          diagnostics.error(c.weight->where, owner + ": 'weight' must be finite");
        }
      }
    }
    if (c.enabled) {
      Value v;
      if (convert_value(*c.enabled, ParamSpec::boolean("enabled"), owner, v, diagnostics)) {
        rc.enabled = std::get<bool>(v.data);
      }
    }
    if (plugin != nullptr)
      rc.params = convert_params(c.params, plugin->descriptor, owner, c.where, diagnostics);
    out.push_back(std::move(rc));
  }
  return out;
}

bool valid_id(const std::string& id) {
  return !id.empty() && std::all_of(id.begin(), id.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
  });
}

// The stages as pass 1 leaves them (file order) and what the later passes look up.
struct StageTable {
  std::vector<ResolvedStage> stages;
  std::vector<const StageSpec*> specs;          // each stage's spec
  std::map<std::string, std::size_t> index_of;  // stage id -> index
};

// Pass 1: ids, plugins, parameters, costs (file order).
StageTable resolve_stages(const PipelineSpec& spec, const Registry& registry, Diagnostics& diagnostics) {
  StageTable t;
  std::vector<std::string> known_kinds = registry.kinds();
  known_kinds.erase(std::remove(known_kinds.begin(), known_kinds.end(), std::string(kCostKind)),
                    known_kinds.end());
  for (const StageSpec& s : spec.stages) {
    if (s.id.empty()) continue;  // already reported by the parser
    const std::string owner = "stage '" + s.id + "'";
    if (!valid_id(s.id)) {
      diagnostics.error(s.id_at, "stage id '" + s.id + "' may use only letters, digits, '_' and '-'");
    }
    if (s.id == kCallerProducer) {
      diagnostics.error(s.id_at, "stage id 'request' is reserved for the request's own data");
      continue;
    }
    if (auto it = t.index_of.find(s.id); it != t.index_of.end()) {
      diagnostics.error(s.id_at, "duplicate stage id '" + s.id + "' (first defined at " +
                                     t.specs[it->second]->id_at.str() + ")");
      continue;
    }
    ResolvedStage r;
    r.id = s.id;
    r.where = s.where;
    if (s.kind.empty()) {
      diagnostics.error(s.where, owner + ": missing 'kind' (one of: " + join(known_kinds) + ")");
    } else if (s.kind == kCostKind) {
      diagnostics.error(s.kind_at,
                        owner + ": cost terms are not stages; list them under a planner's 'costs:'");
    } else if (std::find(known_kinds.begin(), known_kinds.end(), s.kind) == known_kinds.end()) {
      diagnostics.error(s.kind_at, owner + ": unknown kind '" + s.kind + "'" +
                                       suggestion(s.kind, known_kinds) +
                                       " (kinds with registered plugins: " + join(known_kinds) + ")");
    } else if (s.plugin.empty()) {
      diagnostics.error(s.where, owner + ": missing 'plugin' (registered " + s.kind +
                                     " plugins: " + join(plugin_names(registry, s.kind)) + ")");
    } else {
      r.plugin = find_plugin(registry, s.kind, s.plugin, owner, s.plugin_at, diagnostics);
    }
    if (r.plugin != nullptr) {
      r.params = convert_params(s.params, r.plugin->descriptor, owner, s.where, diagnostics);
      r.nested = resolve_nested(s.nested, r.plugin->descriptor, owner, "", "a stage", s.where, registry,
                                diagnostics);
      if (!s.costs.empty() && !r.plugin->descriptor.accepts_costs) {
        diagnostics.error(s.costs.front().where, owner + ": plugin '" + s.plugin + "' takes no cost terms");
      }
    }
    if (r.plugin == nullptr || r.plugin->descriptor.accepts_costs) {
      r.costs = resolve_costs(s, registry, diagnostics);
    }
    t.index_of[s.id] = t.stages.size();
    t.stages.push_back(std::move(r));
    t.specs.push_back(&s);
  }
  if (t.stages.empty() && !diagnostics.has_errors()) {
    diagnostics.error({spec.file.string(), 1, 1}, "the pipeline has no stages");
  }
  return t;
}

std::string describe_outputs(const ResolvedStage& stage) {
  std::vector<std::string> outs;
  for (const auto& o : stage.plugin->descriptor.outputs) outs.push_back(o.name + ": " + o.type);
  return join(outs);
}

// The sources a pipeline without `sources:` gets: its stages' caller inputs
// (PortSpec::from_caller), one per name, in file order; required when any
// stage requires it. One name declared with two types is an error (the second
// type is kept as a source too, so that its stage is not reported again for
// lacking a producer; the pipeline does not load anyway).
std::vector<PortSpec> derive_sources(const StageTable& t, Diagnostics& diagnostics) {
  std::vector<PortSpec> sources;
  std::vector<std::size_t> first;  // the stage that declared each source first
  for (std::size_t i = 0; i < t.stages.size(); ++i) {
    if (t.stages[i].plugin == nullptr) continue;
    for (const PortSpec& in : t.stages[i].plugin->descriptor.inputs) {
      if (!in.from_caller) continue;
      auto same = std::find_if(sources.begin(), sources.end(), [&](const PortSpec& src) {
        return src.name == in.name && src.type == in.type;
      });
      if (same != sources.end()) {
        same->required = same->required || in.required;
        continue;
      }
      auto other = std::find_if(sources.begin(), sources.end(),
                                [&](const PortSpec& src) { return src.name == in.name; });
      if (other != sources.end()) {
        const std::size_t f = first[static_cast<std::size_t>(other - sources.begin())];
        diagnostics.error(t.specs[i]->where, "stage '" + t.stages[i].id + "': caller input '" + in.name +
                                                 "' is " + in.type + ", but stage '" + t.stages[f].id +
                                                 "' (" + t.specs[f]->where.str() + ") takes it as " +
                                                 other->type + "; declare the pipeline's 'sources:'");
      }
      sources.push_back(in);
      first.push_back(i);
    }
  }
  return sources;
}

// Connects `w` to a source of the request that can feed `in`; false when none can.
bool connect_to_source(const std::vector<PortSpec>& sources, const PortSpec& in, Wire& w) {
  for (const auto& src : sources) {
    if (src.type == in.type && (src.name == in.name || w.producer_port.empty())) {
      w.producer = -1;
      w.producer_port = src.name;
      w.connected = true;
      return true;
    }
  }
  return false;
}

// The output of `producer` that can feed `in`: the named port, else one of the same name and type, else
// one of the same type.
const PortSpec* match_output(const ResolvedStage& producer, const PortSpec& in,
                             const std::string& wanted_port) {
  const auto& outs = producer.plugin->descriptor.outputs;
  if (!wanted_port.empty()) {
    auto it =
        std::find_if(outs.begin(), outs.end(), [&](const PortSpec& o) { return o.name == wanted_port; });
    return it == outs.end() ? nullptr : &*it;
  }
  auto same_name = std::find_if(outs.begin(), outs.end(),
                                [&](const PortSpec& o) { return o.name == in.name && o.type == in.type; });
  if (same_name != outs.end()) return &*same_name;
  auto same_type =
      std::find_if(outs.begin(), outs.end(), [&](const PortSpec& o) { return o.type == in.type; });
  return same_type == outs.end() ? nullptr : &*same_type;
}

// Pass 2 for stage `i`: wires each input port of its plugin. Implicit inputs
// come from the nearest earlier stage whose output has the port's type, else
// from the request. Returns the stages it depends on.
std::vector<int> wire_stage(StageTable& t, std::size_t i, const std::vector<PortSpec>& sources,
                            Diagnostics& diagnostics) {
  std::vector<int> depends;
  ResolvedStage& r = t.stages[i];
  const StageSpec& s = *t.specs[i];
  const auto& desc = r.plugin->descriptor;
  const std::string owner = "stage '" + r.id + "'";
  std::vector<std::string> in_names;
  for (const auto& in : desc.inputs) in_names.push_back(in.name);

  std::map<std::string, const InputSpec*> named;  // explicit PORT: PRODUCER
  std::vector<const InputSpec*> listed;           // explicit list of producers
  for (const InputSpec& in : s.inputs) {
    if (in.port.empty()) {
      listed.push_back(&in);
    } else if (desc.find_input(in.port) == nullptr) {
      diagnostics.error(in.where, owner + ": plugin '" + desc.name + "' has no input port '" + in.port + "'" +
                                      suggestion(in.port, in_names) + " (inputs: " + join(in_names) + ")");
    } else {
      named[in.port] = &in;
    }
    if (in.producer != kCallerProducer && t.index_of.count(in.producer) == 0) {
      std::vector<std::string> ids;
      for (const auto& st : t.stages) ids.push_back(st.id);
      diagnostics.error(in.where, owner + ": input from '" + in.producer + "', which is not a stage" +
                                      suggestion(in.producer, ids) + " (stages: " + join(ids) +
                                      ", or 'request')");
    } else if (in.producer == r.id) {
      diagnostics.error(in.where, owner + ": a stage cannot take its own output as input");
    }
  }

  // The outputs of a stage whose plugin is unknown are unknown too: an input
  // that may have come from such a stage was reported already, not again here.
  const bool unknown_producer =
      listed.empty() ? std::any_of(t.stages.begin(), t.stages.begin() + static_cast<std::ptrdiff_t>(i),
                                   [](const ResolvedStage& st) { return st.plugin == nullptr; })
                     : std::any_of(listed.begin(), listed.end(), [&](const InputSpec* l) {
                         const auto it = t.index_of.find(l->producer);
                         return l->producer != kCallerProducer &&
                                (it == t.index_of.end() || t.stages[it->second].plugin == nullptr);
                       });
  for (const PortSpec& in : desc.inputs) {
    Wire w;
    w.port = in.name;
    auto connect_to = [&](const InputSpec& named_in) {
      w.producer_port = named_in.producer_port;
      if (named_in.producer == kCallerProducer) {
        if (!connect_to_source(sources, in, w)) {
          diagnostics.error(named_in.where,
                            owner + ": input '" + in.name + "' (" + in.type + ") is not part of the request");
        }
        return;
      }
      auto it = t.index_of.find(named_in.producer);
      if (it == t.index_of.end() || it->second == i || t.stages[it->second].plugin == nullptr) return;
      const ResolvedStage& producer = t.stages[it->second];
      const PortSpec* out = match_output(producer, in, named_in.producer_port);
      if (out == nullptr || out->type != in.type) {
        diagnostics.error(
            named_in.where,
            owner + ": incompatible port: input '" + in.name + "' expects " + in.type + ", but stage '" +
                named_in.producer + "' (" + producer.plugin->descriptor.kind + " " +
                producer.plugin->descriptor.name + ") produces " +
                (out != nullptr && !named_in.producer_port.empty() ? named_in.producer_port + ": " + out->type
                                                                   : describe_outputs(producer)));
        return;
      }
      w.producer = static_cast<int>(it->second);
      w.producer_port = out->name;
      w.connected = true;
    };
    if (auto it = named.find(in.name); it != named.end()) {
      connect_to(*it->second);
    } else if (!listed.empty()) {
      for (auto li = listed.rbegin(); li != listed.rend() && !w.connected; ++li) {
        const InputSpec& l = **li;
        if (l.producer == kCallerProducer) {
          connect_to_source(sources, in, w);
          continue;
        }
        auto pit = t.index_of.find(l.producer);
        if (pit == t.index_of.end() || pit->second == i || t.stages[pit->second].plugin == nullptr) continue;
        if (const PortSpec* out = match_output(t.stages[pit->second], in, l.producer_port)) {
          if (out->type == in.type) {
            w.producer = static_cast<int>(pit->second);
            w.producer_port = out->name;
            w.connected = true;
          }
        }
      }
      if (!w.connected) connect_to_source(sources, in, w);
    } else {
      for (std::size_t p = i; p-- > 0 && !w.connected;) {
        if (t.stages[p].plugin == nullptr) continue;
        if (const PortSpec* out = match_output(t.stages[p], in, "")) {
          w.producer = static_cast<int>(p);
          w.producer_port = out->name;
          w.connected = true;
        }
      }
      if (!w.connected) connect_to_source(sources, in, w);
    }
    if (!w.connected && in.required && named.count(in.name) == 0 && !unknown_producer) {
      diagnostics.error(s.where, owner + ": input '" + in.name + "' (" + in.type +
                                     ") has no producer: no earlier stage outputs " + in.type +
                                     " and the request does not carry it");
    }
    if (w.connected && w.producer >= 0) depends.push_back(w.producer);
    r.inputs.push_back(std::move(w));
  }
  return depends;
}

// Reports the cycle among the stages `done` leaves out: walks a dependency
// chain among them until a stage repeats.
void report_cycle(const StageTable& t, const std::vector<std::vector<int>>& depends,
                  const std::vector<bool>& done, Diagnostics& diagnostics) {
  std::size_t start = 0;
  while (done[start]) ++start;
  std::vector<std::size_t> path{start};
  std::size_t cur = start;
  while (true) {
    std::size_t next = cur;
    for (int d : depends[cur]) {
      if (!done[d]) {
        next = static_cast<std::size_t>(d);
        break;
      }
    }
    auto seen = std::find(path.begin(), path.end(), next);
    if (seen != path.end()) {
      std::string text;
      for (auto it = seen; it != path.end(); ++it) text += t.stages[*it].id + " <- ";
      text += t.stages[next].id;
      diagnostics.error(t.specs[next]->where,
                        "stage '" + t.stages[next].id + "': the inputs form a cycle: " + text);
      return;
    }
    path.push_back(next);
    cur = next;
  }
}

// Pass 3: the execution order (topological, stable: file order among ready
// stages); empty, with the cycle reported, when the inputs form one.
std::vector<int> execution_order(const StageTable& t, const std::vector<std::vector<int>>& depends,
                                 Diagnostics& diagnostics) {
  std::vector<int> order;
  std::vector<bool> done(t.stages.size(), false);
  for (bool progress = true; progress;) {
    progress = false;
    for (std::size_t i = 0; i < t.stages.size(); ++i) {
      if (done[i]) continue;
      const bool ready = std::all_of(depends[i].begin(), depends[i].end(), [&](int d) { return done[d]; });
      if (ready) {
        done[i] = true;
        order.push_back(static_cast<int>(i));
        progress = true;
      }
    }
  }
  if (order.size() == t.stages.size()) return order;
  report_cycle(t, depends, done, diagnostics);
  return {};
}

}  // namespace

ResolvedPipeline resolve(const PipelineSpec& spec, const Registry& registry,
                         const std::vector<PortSpec>& sources, Diagnostics& diagnostics) {
  ResolvedPipeline out;
  out.name = spec.name.empty() ? spec.file.stem().string() : spec.name;
  out.file = spec.file.string();
  out.sources = sources;
  if (spec.has_sources) {
    out.sources.clear();
    for (const SourceSpec& s : spec.sources)
      out.sources.push_back({s.name, s.type, true, "declared by the pipeline's 'sources'"});
  }

  StageTable table = resolve_stages(spec, registry, diagnostics);
  if (!spec.has_sources && sources.empty()) out.sources = derive_sources(table, diagnostics);
  std::vector<std::vector<int>> depends(table.stages.size());
  for (std::size_t i = 0; i < table.stages.size(); ++i)
    if (table.stages[i].plugin != nullptr) depends[i] = wire_stage(table, i, out.sources, diagnostics);
  const std::vector<int> order = execution_order(table, depends, diagnostics);
  if (order.size() != table.stages.size()) return out;

  // Re-index wires to execution order.
  std::vector<int> position(table.stages.size());
  for (std::size_t k = 0; k < order.size(); ++k) position[order[k]] = static_cast<int>(k);
  for (int idx : order) {
    ResolvedStage r = table.stages[idx];
    for (Wire& w : r.inputs) {
      if (w.producer >= 0) w.producer = position[w.producer];
    }
    out.stages.push_back(std::move(r));
  }
  return out;
}

}  // namespace gopla::detail
