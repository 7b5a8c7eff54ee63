#include "gopla/kernel/stage.hpp"

#include <algorithm>

namespace gopla {

PluginObject::~PluginObject() = default;
Stage::~Stage() = default;

void StageConfig::throw_nested_type_error(const NestedBinding& n) const {
  throw Error("stage '" + id + "' (plugin " + plugin + "): the nested stage '" + n.slot + "' (plugin " +
              n.plugin + ") is not of the class the plugin expects");
}

bool StageIO::has_input(const std::string& port) const {
  return std::any_of(inputs_.begin(), inputs_.end(), [&](const Slot& s) {
    return s.port == port && s.payload != nullptr && !s.payload->empty();
  });
}

const Payload& StageIO::input_payload(const std::string& port) const {
  for (const Slot& s : inputs_) {
    if (s.port != port) continue;
    if (s.payload == nullptr || s.payload->empty()) {
      throw Error("input '" + port + "' is not connected or has no value");
    }
    return *s.payload;
  }
  throw Error("no input port named '" + port + "'");
}

void StageIO::set_output(const std::string& port, Payload value) {
  for (Slot& s : outputs_) {
    if (s.port != port) continue;
    value.keep_alive(owner_);
    *s.payload = std::move(value);
    return;
  }
  throw Error("no output port named '" + port + "'");
}

bool RunContext::should_stop() const {
  if (token_.cancelled()) return true;
  return deadline_ && std::chrono::steady_clock::now() > *deadline_;
}

void RunContext::check() const {
  if (token_.cancelled()) throw CancelledError("stage '" + stage_id_ + "': run cancelled");
  if (deadline_ && std::chrono::steady_clock::now() > *deadline_) {
    throw CancelledError("stage '" + stage_id_ + "': deadline exceeded");
  }
}

}  // namespace gopla
