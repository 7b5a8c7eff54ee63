#include "gopla/kernel/schema.hpp"

#include <algorithm>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

namespace gopla {

using nlohmann::json;

namespace {

json value_json(const Value& v) {
  struct Visitor {
    json operator()(bool b) const { return b; }
    json operator()(std::int64_t i) const { return i; }
    json operator()(double d) const { return d; }
    json operator()(const std::string& s) const { return s; }
    json operator()(const ValueList& list) const {
      json arr = json::array();
      for (const auto& item : list) arr.push_back(value_json(item));
      return arr;
    }
  };
  return std::visit(Visitor{}, v.data);
}

json port_json(const PortSpec& p) {
  return {{"name", p.name}, {"type", p.type}, {"required", p.required}, {"doc", p.doc}};
}

// Schema of one scalar of the given type (a list's element, or the parameter).
json scalar_schema(ParamType type, const ParamSpec& spec) {
  json s;
  switch (type) {
    case ParamType::Bool:
      s["type"] = "boolean";
      break;
    case ParamType::Int:
      s["type"] = "integer";
      break;
    case ParamType::Double:
      s["type"] = "number";
      break;
    case ParamType::String:
    case ParamType::Path:
      s["type"] = "string";
      break;
    case ParamType::Enum:
      s["enum"] = spec.choices;
      break;
    case ParamType::List:
      break;
  }
  if (type == ParamType::Int || type == ParamType::Double) {
    if (spec.min) s["minimum"] = *spec.min;
    if (spec.max) s["maximum"] = *spec.max;
  }
  return s;
}

json param_schema(const ParamSpec& spec) {
  json s;
  if (spec.type == ParamType::List) {
    s["type"] = "array";
    s["items"] = scalar_schema(spec.element, spec);
  } else {
    s = scalar_schema(spec.type, spec);
  }
  s["description"] = spec.doc;
  if (spec.default_value) s["default"] = value_json(*spec.default_value);
  return s;
}

json params_schema(const PluginDescriptor& d) {
  json props = json::object();
  json required = json::array();
  for (const auto& p : d.params) {
    props[p.name] = param_schema(p);
    if (p.required) required.push_back(p.name);
  }
  json s = {{"type", "object"}, {"additionalProperties", false}, {"properties", props}};
  if (!required.empty()) s["required"] = required;
  return s;
}

std::vector<const RegisteredPlugin*> sorted(const Registry& registry) {
  std::vector<const RegisteredPlugin*> all;
  for (const auto& p : registry.all()) all.push_back(&p);
  std::sort(all.begin(), all.end(), [](const auto* a, const auto* b) {
    return std::tie(a->descriptor.kind, a->descriptor.name) <
           std::tie(b->descriptor.kind, b->descriptor.name);
  });
  return all;
}

// What a slot of `kind` accepts as its plugin: the registered ones, and none.
json slot_plugins(const Registry& registry, const std::string& kind) {
  json names = json::array();
  for (const auto* p : registry.of_kind(kind)) names.push_back(p->descriptor.name);
  names.push_back("none");
  return names;
}

// The schema of each slot of `d` by name, and false for the other names of
// `all_slots` (slots that other plugins declare at the same place). A slot
// takes a plugin name, none, or a map checked against its kind's nested
// definition, and against its default plugin's when the map names none.
json nested_properties(const PluginDescriptor& d, const std::set<std::string>& all_slots,
                       const Registry& registry) {
  json props = json::object();
  for (const auto& name : all_slots)
    if (d.find_nested(name) == nullptr) props[name] = false;
  for (const NestedSlot& slot : d.nested) {
    const json of_kind = {{"$ref", "#/definitions/nested." + slot.kind}};
    json map = {{"allOf", json::array({of_kind, {{"required", {"plugin"}}}})}};  // no default: name one
    if (!slot.default_plugin.empty() && registry.find(slot.kind, slot.default_plugin) != nullptr) {
      const json unnamed = {{"not", {{"required", {"plugin"}}}}};
      const json defaults = {{"$ref", "#/definitions/nested." + slot.kind + "." + slot.default_plugin}};
      map = {{"allOf", json::array({of_kind, {{"if", unnamed}, {"then", defaults}}})}};
    }
    props[slot.name] = {
        {"description", slot.doc + " (kind " + slot.kind + "; default " +
                            (slot.default_plugin.empty() ? "none" : slot.default_plugin) + ")"},
        {"oneOf", json::array({{{"enum", slot_plugins(registry, slot.kind)}}, map})}};
  }
  return props;
}

}  // namespace

json describe_plugin(const RegisteredPlugin& plugin) {
  const auto& d = plugin.descriptor;
  json params = json::array();
  for (const auto& p : d.params) {
    json j = {{"name", p.name},
              {"type", to_string(p.type)},
              {"doc", p.doc},
              {"required", p.required},
              {"type_text", p.type_text()}};
    if (p.type == ParamType::List) j["element"] = to_string(p.element);
    if (p.default_value) j["default"] = value_json(*p.default_value);
    if (p.min) j["min"] = *p.min;
    if (p.max) j["max"] = *p.max;
    if (!p.choices.empty()) j["choices"] = p.choices;
    params.push_back(j);
  }
  json inputs = json::array();
  for (const auto& p : d.inputs) {
    json j = port_json(p);
    j["from_caller"] = p.from_caller;
    inputs.push_back(j);
  }
  json outputs = json::array();
  for (const auto& p : d.outputs) outputs.push_back(port_json(p));
  json nested = json::array();
  for (const auto& n : d.nested) {
    json j = {{"name", n.name}, {"kind", n.kind}, {"doc", n.doc}};
    if (!n.default_plugin.empty()) j["default"] = n.default_plugin;
    nested.push_back(j);
  }
  return {{"name", d.name},
          {"kind", d.kind},
          {"version", d.version},
          {"doc", d.doc},
          {"library", plugin.library},
          {"params", params},
          {"inputs", inputs},
          {"outputs", outputs},
          {"accepts_costs", d.accepts_costs},
          {"nested", nested}};
}

json describe_plugins(const Registry& registry) {
  json out = json::array();
  for (const auto* p : sorted(registry)) out.push_back(describe_plugin(*p));
  return out;
}

json pipeline_schema(const Registry& registry) {
  json defs = json::object();
  json stage_rules = json::array();
  json cost_rules = json::array();
  std::vector<std::string> stage_kinds;
  std::vector<std::string> stage_plugins;
  std::map<std::string, std::vector<std::string>> plugins_of_kind;
  std::vector<std::string> cost_plugins;
  // Slot names by the kind of the plugins that declare them, those of all
  // stage plugins, and the kinds that slots take.
  std::map<std::string, std::set<std::string>> slots_of_kind;
  std::set<std::string> stage_slots;
  std::set<std::string> nested_kinds;
  for (const auto* p : sorted(registry)) {
    for (const auto& slot : p->descriptor.nested) {
      slots_of_kind[p->descriptor.kind].insert(slot.name);
      if (p->descriptor.kind != kCostKind) stage_slots.insert(slot.name);
      nested_kinds.insert(slot.kind);
    }
  }
  for (const auto* p : sorted(registry)) {
    const auto& d = p->descriptor;
    const std::string def = "params." + d.kind + "." + d.name;
    defs[def] = params_schema(d);
    const json ref = {{"$ref", "#/definitions/" + def}};
    if (d.kind == kCostKind) {
      cost_plugins.push_back(d.name);
      cost_rules.push_back(
          {{"if", {{"properties", {{"plugin", {{"const", d.name}}}}}, {"required", {"plugin"}}}},
           {"then", {{"properties", {{"params", ref}}}}}});
      continue;
    }
    if (std::find(stage_kinds.begin(), stage_kinds.end(), d.kind) == stage_kinds.end()) {
      stage_kinds.push_back(d.kind);
    }
    if (std::find(stage_plugins.begin(), stage_plugins.end(), d.name) == stage_plugins.end()) {
      stage_plugins.push_back(d.name);
    }
    plugins_of_kind[d.kind].push_back(d.name);
    json then = {{"properties", {{"params", ref}}}};
    // As the validator does: only plugins that accept costs may carry any.
    if (!d.accepts_costs) then["properties"]["costs"] = {{"maxItems", 0}};
    then["properties"].update(nested_properties(d, stage_slots, registry));
    stage_rules.push_back({{"if",
                            {{"properties", {{"kind", {{"const", d.kind}}}, {"plugin", {{"const", d.name}}}}},
                             {"required", {"kind", "plugin"}}}},
                           {"then", then}});
  }
  // The plugin must be one of its kind's: a translator stage cannot name a mapper.
  for (const auto& [kind, names] : plugins_of_kind) {
    stage_rules.push_back({{"if", {{"properties", {{"kind", {{"const", kind}}}}}, {"required", {"kind"}}}},
                           {"then", {{"properties", {{"plugin", {{"enum", names}}}}}}}});
  }
  // A nested stage of each kind that slots take: its plugin, params and own slots.
  for (const auto& kind : nested_kinds) {
    json props = {{"plugin", {{"enum", slot_plugins(registry, kind)}}}, {"params", {{"type", "object"}}}};
    for (const auto& name : slots_of_kind[kind]) props[name] = json::object();
    json rules = json::array();
    for (const auto* p : registry.of_kind(kind)) {
      const auto& d = p->descriptor;
      const std::string def = "nested." + kind + "." + d.name;
      json own = {{"params", {{"$ref", "#/definitions/params." + kind + "." + d.name}}}};
      own.update(nested_properties(d, slots_of_kind[kind], registry));
      defs[def] = {{"properties", own}};
      rules.push_back({{"if", {{"properties", {{"plugin", {{"const", d.name}}}}}, {"required", {"plugin"}}}},
                       {"then", {{"$ref", "#/definitions/" + def}}}});
    }
    json nested = {{"type", "object"}, {"additionalProperties", false}, {"properties", props}};
    if (!rules.empty()) nested["allOf"] = rules;
    defs["nested." + kind] = nested;
  }
  const json id = {{"type", "string"}, {"pattern", "^[A-Za-z0-9_-]+$"}};
  defs["cost"] = {{"type", "object"},
                  {"additionalProperties", false},
                  {"properties",
                   {{"id", id},
                    {"plugin", {{"enum", cost_plugins}}},
                    {"weight", {{"type", "number"}, {"minimum", 0}}},
                    {"enabled", {{"type", "boolean"}}},
                    {"params", {{"type", "object"}}},
                    {"remove", {{"type", "boolean"}}}}},
                  {"allOf", cost_rules}};
  defs["stage"] = {{"type", "object"},
                   {"additionalProperties", false},
                   {"required", {"id"}},
                   {"properties",
                    {{"id", id},
                     {"kind", {{"enum", stage_kinds}}},
                     {"plugin", {{"enum", stage_plugins}}},
                     {"params", {{"type", "object"}}},
                     {"inputs",
                      {{"oneOf",
                        {{{"type", "object"}, {"additionalProperties", {{"type", "string"}}}},
                         {{"type", "array"}, {"items", {{"type", "string"}}}}}}}},
                     {"costs", {{"type", "array"}, {"items", {{"$ref", "#/definitions/cost"}}}}},
                     {"remove", {{"type", "boolean"}}}}},
                   {"allOf", stage_rules}};
  // The slots of the stage plugins are keys of a stage too; each plugin's rule says which are its own.
  for (const auto& name : stage_slots) defs["stage"]["properties"][name] = json::object();
  defs["complete_stage"] = {{"required", {"id", "kind", "plugin"}}};
  return {
      {"$schema", "http://json-schema.org/draft-07/schema#"},
      {"title", "gopla pipeline"},
      {"description", "A gopla pipeline graph (generated by `gopla schema` from the plugin descriptors)."},
      {"type", "object"},
      {"additionalProperties", false},
      {"required", {"gopla"}},
      {"properties",
       {{"gopla", {{"const", 1}, {"description", "format major version"}}},
        {"name", {{"type", "string"}}},
        {"description", {{"type", "string"}}},
        {"sources",
         {{"type", "object"},
          {"minProperties", 1},
          {"additionalProperties", {{"type", "string"}}},
          {"description",
           "values the caller hands to run(), NAME: PAYLOAD_TYPE; default: the inputs the stages' "
           "plugins take from the caller"}}},
        {"extends", {{"type", "string"}, {"description", "base pipeline, relative to this file"}}},
        {"stages", {{"type", "array"}, {"items", {{"$ref", "#/definitions/stage"}}}}}}},
      // Without `extends`, every stage must name its kind and plugin.
      {"if", {{"not", {{"required", {"extends"}}}}}},
      {"then",
       {{"required", {"gopla", "stages"}},
        {"properties", {{"stages", {{"items", {{"$ref", "#/definitions/complete_stage"}}}}}}}}},
      {"definitions", defs}};
}

}  // namespace gopla
