#include "gopla/kernel/registry.hpp"

#include <algorithm>
#include <cctype>
#include <set>

#include "gopla/kernel/pipeline_spec.hpp"

namespace gopla {

namespace {
void check_descriptor(const PluginDescriptor& d) {
  auto fail = [&](const std::string& what) {
    throw Error("plugin '" + d.name + "' (" + d.kind + "): invalid descriptor: " + what);
  };
  if (d.name.empty()) fail("empty name");
  if (d.kind.empty()) fail("empty kind");
  std::set<std::string> seen;
  for (const auto& p : d.params) {
    if (p.name.empty()) fail("parameter without a name");
    if (!seen.insert(p.name).second) fail("parameter '" + p.name + "' declared twice");
    if (p.type == ParamType::Enum && p.choices.empty()) fail("enum '" + p.name + "' has no choices");
    if (p.required && p.default_value) fail("required parameter '" + p.name + "' has a default");
  }
  seen.clear();
  for (const auto& port : d.inputs) {
    if (!seen.insert(port.name).second) fail("input port '" + port.name + "' declared twice");
  }
  seen.clear();
  for (const auto& port : d.outputs) {
    if (!seen.insert(port.name).second) fail("output port '" + port.name + "' declared twice");
    if (port.from_caller) fail("output port '" + port.name + "' cannot come from the caller");
  }
  // A slot is a key of the stage in YAML: not a stage field, nor a parameter's name.
  if (d.kind == kCostKind && !d.nested.empty()) fail("a cost term cannot own nested stages");
  seen.clear();
  for (const auto& slot : d.nested) {
    const bool identifier = !slot.name.empty() && std::all_of(slot.name.begin(), slot.name.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
    });
    if (!identifier) fail("nested stage '" + slot.name + "' needs a name of letters, digits and '_'");
    if (!seen.insert(slot.name).second) fail("nested stage '" + slot.name + "' declared twice");
    if (std::find(kStageFields.begin(), kStageFields.end(), slot.name) != kStageFields.end())
      fail("nested stage '" + slot.name + "' has the name of a stage field");
    if (d.find_param(slot.name) != nullptr)
      fail("nested stage '" + slot.name + "' has the name of a parameter");
    if (slot.kind.empty() || slot.kind == kCostKind)
      fail("nested stage '" + slot.name + "' needs a kind other than cost (cost terms go under costs:)");
    if (slot.default_plugin == "none") fail("nested stage '" + slot.name + "': 'none' is not a plugin name");
  }
}
}  // namespace

void Registry::add(RegisteredPlugin plugin) {
  check_descriptor(plugin.descriptor);
  if (const auto* existing = find(plugin.descriptor.kind, plugin.descriptor.name)) {
    throw Error(plugin.descriptor.kind + " plugin '" + plugin.descriptor.name + "' from " + plugin.library +
                " is already registered by " + existing->library);
  }
  plugins_.push_back(std::move(plugin));
}

const RegisteredPlugin* Registry::find(const std::string& kind, const std::string& name) const {
  auto it = std::find_if(plugins_.begin(), plugins_.end(), [&](const RegisteredPlugin& p) {
    return p.descriptor.kind == kind && p.descriptor.name == name;
  });
  return it == plugins_.end() ? nullptr : &*it;
}

std::vector<const RegisteredPlugin*> Registry::of_kind(const std::string& kind) const {
  std::vector<const RegisteredPlugin*> out;
  for (const auto& p : plugins_) {
    if (p.descriptor.kind == kind) out.push_back(&p);
  }
  std::sort(out.begin(), out.end(),
            [](const auto* a, const auto* b) { return a->descriptor.name < b->descriptor.name; });
  return out;
}

std::vector<std::string> Registry::kinds() const {
  std::set<std::string> kinds;
  for (const auto& p : plugins_) kinds.insert(p.descriptor.kind);
  return {kinds.begin(), kinds.end()};
}

std::shared_ptr<PluginObject> Registry::create(const RegisteredPlugin& plugin,
                                               const StageConfig& config) const {
  const std::string who = "stage '" + config.id + "' (plugin " + plugin.descriptor.name + ")";
  std::unique_ptr<PluginObject> object;
  try {
    object = plugin.factory(config);
  } catch (const InputError& e) {
    throw InputError(who + ": " + e.what());
  } catch (const std::exception& e) {
    throw Error(who + ": construction failed: " + e.what());
  } catch (...) {
    throw Error(who + ": construction failed with an unknown exception");
  }
  if (!object) throw Error(who + ": factory returned nothing");
  // The deleter holds the library handle: the code that destroys the object
  // lives in that library, so it must stay loaded until then.
  auto handle = plugin.library_handle;
  return {object.release(), [handle](PluginObject* p) { delete p; }};
}

void Registrar::add(PluginDescriptor descriptor, PluginFactory factory) {
  registry_.add(RegisteredPlugin{handle_, std::move(descriptor), std::move(factory), library_});
  ++added_;
}

}  // namespace gopla
