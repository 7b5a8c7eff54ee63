// The generic stage interface the executor drives. Plugin authors derive from
// the kind interfaces in gopla/stages/ instead, which implement run() on typed
// inputs; this header is what those interfaces are built on.
#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gopla/kernel/descriptor.hpp"
#include "gopla/kernel/param.hpp"
#include "gopla/kernel/payload.hpp"

namespace gopla {

class Logger;

// A required port carrying payload type T (its registered name), for descriptors.
template <typename T>
[[nodiscard]] PortSpec typed_port(const char* name, const char* doc) {
  return PortSpec{name, std::string(PayloadTraits<T>::name), true, doc};
}

// Base of every object a plugin factory makes: stages and cost terms. The
// destructor is defined in the kernel so that RTTI has one home.
class PluginObject {
 public:
  PluginObject() = default;
  PluginObject(const PluginObject&) = delete;
  PluginObject& operator=(const PluginObject&) = delete;
  virtual ~PluginObject();
};

// A cost term configured under a stage's `costs:`; made by the kernel, owned by the stage.
struct CostBinding {
  std::string id;  // `id:` of the entry, default the plugin name
  std::string plugin;
  double weight = 1.0;
  bool enabled = true;
  std::shared_ptr<PluginObject> object;  // keeps its library loaded
};

// A nested stage of a slot the plugin declares (NestedSlot); made by the
// kernel, owned by the plugin's object. `object` is null when the slot is
// empty (`SLOT: none`, or no default).
struct NestedBinding {
  std::string slot;
  std::string plugin;                    // empty when the slot is empty
  std::shared_ptr<PluginObject> object;  // keeps its library loaded
};

// What a stage (or cost term, or nested stage) is constructed with.
struct StageConfig {
  std::string id;                  // stage id from the YAML ("STAGE.SLOT" for a nested stage)
  std::string plugin;              // plugin name
  Params params;                   // validated, defaults filled in
  std::vector<CostBinding> costs;  // only for plugins that accept costs
  // One per slot the plugin declares, in its descriptor's order.
  std::vector<NestedBinding> nested{};

  // The object of slot `slot` as a T (e.g. Translator), sharing its
  // ownership; null when the slot is empty or not there. Throws Error when
  // the object is not a T.
  template <typename T>
  [[nodiscard]] std::shared_ptr<T> nested_stage(const std::string& slot) const {
    for (const NestedBinding& n : nested) {
      if (n.slot != slot || !n.object) continue;
      auto* typed = dynamic_cast<T*>(n.object.get());
      if (typed == nullptr) throw_nested_type_error(n);
      return std::shared_ptr<T>(n.object, typed);
    }
    return nullptr;
  }

 private:
  [[noreturn]] void throw_nested_type_error(const NestedBinding& n) const;
};

// Shared between a caller and a running pipeline; cancel() from any thread.
class CancellationToken {
 public:
  CancellationToken() : flag_(std::make_shared<std::atomic<bool>>(false)) {}
  void cancel() const { flag_->store(true, std::memory_order_relaxed); }
  [[nodiscard]] bool cancelled() const { return flag_->load(std::memory_order_relaxed); }

 private:
  std::shared_ptr<std::atomic<bool>> flag_;
};

// Inputs and outputs of one stage during one run. Port lookups are by name
// over a handful of entries; the wiring itself was resolved at build time.
class StageIO {
 public:
  struct Slot {
    std::string port;
    Payload* payload = nullptr;  // null: optional input not connected
  };

  StageIO(std::vector<Slot> inputs, std::vector<Slot> outputs, std::shared_ptr<const void> owner)
      : inputs_(std::move(inputs)), outputs_(std::move(outputs)), owner_(std::move(owner)) {}

  [[nodiscard]] bool has_input(const std::string& port) const;

  template <typename T>
  [[nodiscard]] const T& input(const std::string& port) const {
    return input_payload(port).get<T>();
  }
  // Null when an optional input is not connected.
  template <typename T>
  [[nodiscard]] const T* optional_input(const std::string& port) const {
    return has_input(port) ? &input_payload(port).get<T>() : nullptr;
  }
  template <typename T>
  void output(const std::string& port, T value) {
    set_output(port, Payload::make<T>(std::move(value)));
  }

  [[nodiscard]] const Payload& input_payload(const std::string& port) const;
  void set_output(const std::string& port, Payload value);

 private:
  std::vector<Slot> inputs_;
  std::vector<Slot> outputs_;
  std::shared_ptr<const void> owner_;  // the stage's library, attached to outputs
};

// Per-run context handed to every stage call.
class RunContext {
 public:
  RunContext(std::string stage_id, CancellationToken token,
             std::optional<std::chrono::steady_clock::time_point> deadline, StageIO* io)
      : stage_id_(std::move(stage_id)), token_(std::move(token)), deadline_(deadline), io_(io) {}

  [[nodiscard]] const std::string& stage_id() const { return stage_id_; }
  [[nodiscard]] bool should_stop() const;
  // Throws CancelledError when cancelled or past the deadline. Long loops call it.
  void check() const;
  [[nodiscard]] std::optional<std::chrono::steady_clock::time_point> deadline() const { return deadline_; }
  // Extra ports a plugin declared beyond its kind's own.
  [[nodiscard]] StageIO& io() const { return *io_; }

 private:
  std::string stage_id_;
  CancellationToken token_;
  std::optional<std::chrono::steady_clock::time_point> deadline_;
  StageIO* io_;
};

class Stage : public PluginObject {
 public:
  ~Stage() override;

  virtual void run(StageIO& io, RunContext& ctx) = 0;
};

}  // namespace gopla
