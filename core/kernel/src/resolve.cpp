// Semantic validation of a PipelineSpec against the registry.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <set>

#include "resolved_pipeline.hpp"

namespace gopla::detail {

namespace fs = std::filesystem;

namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// "; did you mean 'x'?" when a candidate is close, else "".
std::string suggestion(const std::string& wrong, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, wrong.size() / 3) + 1;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(wrong, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best.empty() ? "" : "; did you mean '" + best + "'?";
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out.empty() ? "none" : out;
}

bool parse_bool(const RawValue& raw, bool& out) {
  if (raw.form != RawValue::Form::Scalar || raw.quoted) return false;
  std::string s = raw.scalar;
  std::transform(s.begin(), s.end(), s.begin(), ::tolower);
  if (s == "true" || s == "false") {
    out = s == "true";
    return true;
  }
  return false;
}

bool parse_int(const RawValue& raw, std::int64_t& out) {
  if (raw.form != RawValue::Form::Scalar || raw.quoted || raw.scalar.empty()) return false;
  const char* begin = raw.scalar.data();
  const char* end = begin + raw.scalar.size();
  if (*begin == '+') ++begin;
  auto [ptr, ec] = std::from_chars(begin, end, out);
  return ec == std::errc() && ptr == end;
}

bool parse_double(const RawValue& raw, double& out) {
  if (raw.form != RawValue::Form::Scalar || raw.quoted || raw.scalar.empty()) return false;
  std::string s = raw.scalar;
  if (s == ".inf" || s == "+.inf") {
    out = HUGE_VAL;
    return true;
  }
  if (s == "-.inf") {
    out = -HUGE_VAL;
    return true;
  }
  const char* begin = s.data();
  const char* end = begin + s.size();
  if (*begin == '+') ++begin;
  auto [ptr, ec] = std::from_chars(begin, end, out);
  return ec == std::errc() && ptr == end && !std::isnan(out);
}

// Converts a scalar to one element type (no lists of lists).
bool convert_scalar(const RawValue& raw, ParamType type, const ParamSpec& spec, Value& out,
                    std::string& why) {
  switch (type) {
    case ParamType::Bool: {
      bool b = false;
      if (!parse_bool(raw, b)) return why = "expected true or false", false;
      out = b;
      return true;
    }
    case ParamType::Int: {
      std::int64_t i = 0;
      if (!parse_int(raw, i)) return why = "expected an integer", false;
      out = i;
      return true;
    }
    case ParamType::Double: {
      double d = 0;
      if (!parse_double(raw, d)) return why = "expected a number", false;
      out = d;
      return true;
    }
    case ParamType::String:
      if (raw.form != RawValue::Form::Scalar) return why = "expected a string", false;
      out = raw.scalar;
      return true;
    case ParamType::Path: {
      if (raw.form != RawValue::Form::Scalar || raw.scalar.empty()) {
        return why = "expected a file path", false;
      }
      fs::path p = raw.scalar;
      if (p.is_relative() && !raw.base_dir.empty()) p = raw.base_dir / p;
      out = p.lexically_normal().string();
      return true;
    }
    case ParamType::Enum:
      if (raw.form != RawValue::Form::Scalar ||
          std::find(spec.choices.begin(), spec.choices.end(), raw.scalar) == spec.choices.end()) {
        why = "expected one of " + join(spec.choices);
        return false;
      }
      out = raw.scalar;
      return true;
    case ParamType::List:
      why = "lists of lists are not supported";
      return false;
  }
  return false;
}

bool in_range(const Value& v, const ParamSpec& spec) {
  double x = 0;
  if (const auto* i = std::get_if<std::int64_t>(&v.data)) {
    x = static_cast<double>(*i);
  } else if (const auto* d = std::get_if<double>(&v.data)) {
    x = *d;
  } else {
    return true;
  }
  return (!spec.min || x >= *spec.min) && (!spec.max || x <= *spec.max);
}

}  // namespace

bool convert_value(const RawValue& raw, const ParamSpec& spec, const std::string& owner, Value& out,
                   Diagnostics& diagnostics) {
  auto fail = [&](const std::string& why) {
    diagnostics.error(raw.where, owner + ": parameter '" + spec.name + "' must be " + spec.type_text() +
                                     " (" + why + ", got " + raw.describe() + ")");
    return false;
  };
  std::string why;
  if (spec.type == ParamType::List) {
    if (raw.form != RawValue::Form::Sequence) return fail("expected a list like [a, b]");
    ValueList items;
    for (const RawValue& item : raw.items) {
      Value v;
      if (!convert_scalar(item, spec.element, spec, v, why)) {
        diagnostics.error(item.where, owner + ": element of '" + spec.name + "' must be " +
                                          to_string(spec.element) + " (" + why + ", got " + item.describe() +
                                          ")");
        return false;
      }
      if (!in_range(v, spec)) {
        diagnostics.error(item.where, owner + ": element " + v.str() + " of '" + spec.name +
                                          "' is out of range: must be " + spec.type_text());
        return false;
      }
      items.push_back(std::move(v));
    }
    out = std::move(items);
    return true;
  }
  if (!convert_scalar(raw, spec.type, spec, out, why)) return fail(why);
  if (!in_range(out, spec)) {
    diagnostics.error(raw.where, owner + ": parameter '" + spec.name + "' = " + out.str() +
                                     " is out of range: must be " + spec.type_text());
    return false;
  }
  return true;
}

namespace {

// Types the raw parameters of one stage or cost term; fills defaults.
Params convert_params(const std::vector<RawParam>& raw, const PluginDescriptor& d, const std::string& owner,
                      const SourceLocation& owner_at, Diagnostics& diagnostics) {
  Params params;
  std::vector<std::string> names;
  for (const auto& spec : d.params) names.push_back(spec.name);
  for (const RawParam& r : raw) {
    const ParamSpec* spec = d.find_param(r.name);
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

  // Pass 1: ids, plugins, parameters, costs (file order).
  std::vector<ResolvedStage> stages;
  std::vector<const StageSpec*> specs;
  std::map<std::string, std::size_t> index_of;
  std::vector<std::string> known_kinds = registry.kinds();
  known_kinds.erase(std::remove(known_kinds.begin(), known_kinds.end(), std::string(kCostKind)),
                    known_kinds.end());
  for (const StageSpec& s : spec.stages) {
    if (s.id.empty()) continue;  // already reported by the parser
    const std::string owner = "stage '" + s.id + "'";
    if (!valid_id(s.id)) {
      diagnostics.error(s.id_at, "stage id '" + s.id + "' may use only letters, digits, '_' and '-'");
    }
    if (s.id == kRequestProducer) {
      diagnostics.error(s.id_at, "stage id 'request' is reserved for the request's own data");
      continue;
    }
    if (auto it = index_of.find(s.id); it != index_of.end()) {
      diagnostics.error(s.id_at, "duplicate stage id '" + s.id + "' (first defined at " +
                                     specs[it->second]->id_at.str() + ")");
      continue;
    }
    ResolvedStage r;
    r.id = s.id;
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
      if (!s.costs.empty() && !r.plugin->descriptor.accepts_costs) {
        diagnostics.error(s.costs.front().where, owner + ": plugin '" + s.plugin + "' takes no cost terms");
      }
    }
    if (r.plugin == nullptr || r.plugin->descriptor.accepts_costs) {
      r.costs = resolve_costs(s, registry, diagnostics);
    }
    index_of[s.id] = stages.size();
    stages.push_back(std::move(r));
    specs.push_back(&s);
  }
  if (stages.empty() && !diagnostics.has_errors()) {
    diagnostics.error({spec.file.string(), 1, 1}, "the pipeline has no stages");
  }

  // Pass 2: wiring. Implicit inputs come from the nearest earlier stage whose
  // output has the port's type, else from the request.
  auto describe_outputs = [&](std::size_t i) {
    std::vector<std::string> outs;
    for (const auto& o : stages[i].plugin->descriptor.outputs) outs.push_back(o.name + ": " + o.type);
    return join(outs);
  };
  auto find_source = [&](const PortSpec& in, Wire& w) {
    for (const auto& src : out.sources) {
      if (src.type == in.type && (src.name == in.name || w.producer_port.empty())) {
        w.producer = -1;
        w.producer_port = src.name;
        w.connected = true;
        return true;
      }
    }
    return false;
  };
  // Output of stage `p` that can feed `in`: the named port, else one of the same type.
  auto match_output = [&](std::size_t p, const PortSpec& in,
                          const std::string& wanted_port) -> const PortSpec* {
    const auto& outs = stages[p].plugin->descriptor.outputs;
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
  };

  std::vector<std::vector<int>> depends(stages.size());
  for (std::size_t i = 0; i < stages.size(); ++i) {
    ResolvedStage& r = stages[i];
    if (r.plugin == nullptr) continue;
    const StageSpec& s = *specs[i];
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
        diagnostics.error(in.where, owner + ": plugin '" + desc.name + "' has no input port '" + in.port +
                                        "'" + suggestion(in.port, in_names) + " (inputs: " + join(in_names) +
                                        ")");
      } else {
        named[in.port] = &in;
      }
      if (in.producer != kRequestProducer && index_of.count(in.producer) == 0) {
        std::vector<std::string> ids;
        for (const auto& st : stages) ids.push_back(st.id);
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
        listed.empty() ? std::any_of(stages.begin(), stages.begin() + static_cast<std::ptrdiff_t>(i),
                                     [](const ResolvedStage& st) { return st.plugin == nullptr; })
                       : std::any_of(listed.begin(), listed.end(), [&](const InputSpec* l) {
                           const auto it = index_of.find(l->producer);
                           return l->producer != kRequestProducer &&
                                  (it == index_of.end() || stages[it->second].plugin == nullptr);
                         });
    for (const PortSpec& in : desc.inputs) {
      Wire w;
      w.port = in.name;
      auto connect_to = [&](const InputSpec& named_in) {
        w.producer_port = named_in.producer_port;
        if (named_in.producer == kRequestProducer) {
          if (!find_source(in, w)) {
            diagnostics.error(named_in.where, owner + ": input '" + in.name + "' (" + in.type +
                                                  ") is not part of the request");
          }
          return;
        }
        auto it = index_of.find(named_in.producer);
        if (it == index_of.end() || it->second == i || stages[it->second].plugin == nullptr) return;
        const PortSpec* out = match_output(it->second, in, named_in.producer_port);
        if (out == nullptr || out->type != in.type) {
          diagnostics.error(named_in.where, owner + ": incompatible port: input '" + in.name + "' expects " +
                                                in.type + ", but stage '" + named_in.producer + "' (" +
                                                stages[it->second].plugin->descriptor.kind + " " +
                                                stages[it->second].plugin->descriptor.name + ") produces " +
                                                (out != nullptr && !named_in.producer_port.empty()
                                                     ? named_in.producer_port + ": " + out->type
                                                     : describe_outputs(it->second)));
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
          if (l.producer == kRequestProducer) {
            find_source(in, w);
            continue;
          }
          auto pit = index_of.find(l.producer);
          if (pit == index_of.end() || pit->second == i || stages[pit->second].plugin == nullptr) continue;
          if (const PortSpec* out = match_output(pit->second, in, l.producer_port)) {
            if (out->type == in.type) {
              w.producer = static_cast<int>(pit->second);
              w.producer_port = out->name;
              w.connected = true;
            }
          }
        }
        if (!w.connected) find_source(in, w);
      } else {
        for (std::size_t p = i; p-- > 0 && !w.connected;) {
          if (stages[p].plugin == nullptr) continue;
          if (const PortSpec* out = match_output(p, in, "")) {
            w.producer = static_cast<int>(p);
            w.producer_port = out->name;
            w.connected = true;
          }
        }
        if (!w.connected) find_source(in, w);
      }
      if (!w.connected && in.required && named.count(in.name) == 0 && !unknown_producer) {
        diagnostics.error(s.where, owner + ": input '" + in.name + "' (" + in.type +
                                       ") has no producer: no earlier stage outputs " + in.type +
                                       " and the request does not carry it");
      }
      if (w.connected && w.producer >= 0) depends[i].push_back(w.producer);
      r.inputs.push_back(std::move(w));
    }
  }

  // Pass 3: topological order (stable: file order among ready stages).
  std::vector<int> order;
  std::vector<int> pending(stages.size());
  for (std::size_t i = 0; i < stages.size(); ++i) pending[i] = static_cast<int>(depends[i].size());
  std::vector<bool> done(stages.size(), false);
  for (bool progress = true; progress;) {
    progress = false;
    for (std::size_t i = 0; i < stages.size(); ++i) {
      if (done[i]) continue;
      const bool ready = std::all_of(depends[i].begin(), depends[i].end(), [&](int d) { return done[d]; });
      if (ready) {
        done[i] = true;
        order.push_back(static_cast<int>(i));
        progress = true;
      }
    }
  }
  if (order.size() != stages.size()) {
    // Walk a dependency chain among the stuck stages until a stage repeats.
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
        for (auto it = seen; it != path.end(); ++it) text += stages[*it].id + " <- ";
        text += stages[next].id;
        diagnostics.error(specs[next]->where,
                          "stage '" + stages[next].id + "': the inputs form a cycle: " + text);
        break;
      }
      path.push_back(next);
      cur = next;
    }
    return out;
  }

  // Re-index wires to execution order.
  std::vector<int> position(stages.size());
  for (std::size_t k = 0; k < order.size(); ++k) position[order[k]] = static_cast<int>(k);
  for (int idx : order) {
    ResolvedStage r = stages[idx];
    for (Wire& w : r.inputs) {
      if (w.producer >= 0) w.producer = position[w.producer];
    }
    out.stages.push_back(std::move(r));
  }
  return out;
}

}  // namespace gopla::detail
