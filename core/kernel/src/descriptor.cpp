#include "gopla/kernel/descriptor.hpp"

#include <algorithm>

#include "gopla/kernel/error.hpp"

namespace gopla {

namespace {
template <typename Vec>
auto* find_named(Vec& items, const std::string& name) {
  auto it = std::find_if(items.begin(), items.end(), [&](const auto& x) { return x.name == name; });
  return it == items.end() ? nullptr : &*it;
}
}  // namespace

PluginDescriptor& PluginDescriptor::optional_input(const std::string& port_name) {
  auto* port = find_named(inputs, port_name);
  if (port == nullptr) throw Error("plugin '" + name + "' has no input port '" + port_name + "'");
  port->required = false;
  return *this;
}

const ParamSpec* PluginDescriptor::find_param(const std::string& param_name) const {
  return find_named(params, param_name);
}
const PortSpec* PluginDescriptor::find_input(const std::string& port_name) const {
  return find_named(inputs, port_name);
}
const PortSpec* PluginDescriptor::find_output(const std::string& port_name) const {
  return find_named(outputs, port_name);
}
const NestedSlot* PluginDescriptor::find_nested(const std::string& slot_name) const {
  return find_named(nested, slot_name);
}

PluginDescriptor describe_plugin(std::string kind, std::string name, std::string version, std::string doc) {
  PluginDescriptor d;
  d.kind = std::move(kind);
  d.name = std::move(name);
  d.version = std::move(version);
  d.doc = std::move(doc);
  return d;
}

}  // namespace gopla
