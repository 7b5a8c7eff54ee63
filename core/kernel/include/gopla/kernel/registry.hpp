// The registry of plugins: descriptors and factories, keyed by (kind, name).
// Libraries fill it through the Registrar handed to their entry function;
// programs that embed the kernel may register in-process plugins directly.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "gopla/kernel/descriptor.hpp"
#include "gopla/kernel/stage.hpp"

namespace gopla {

using PluginFactory = std::function<std::unique_ptr<PluginObject>(const StageConfig&)>;

struct RegisteredPlugin {
  // Declared first so that it is destroyed last: the factory's code (and the
  // descriptor's defaults) live in the library this handle keeps loaded.
  std::shared_ptr<const void> library_handle;
  PluginDescriptor descriptor;
  PluginFactory factory;
  std::string library;  // file it came from; "(built in)" for in-process plugins
};

class Registry {
 public:
  // Throws Error on a duplicate (kind, name) or an invalid descriptor.
  void add(RegisteredPlugin plugin);

  // Registers plugin class T: T::describe() gives its descriptor and
  // T(const StageConfig&) constructs it.
  template <typename T>
  void add_type(std::string library = "(built in)") {
    add(RegisteredPlugin{nullptr, T::describe(),
                         [](const StageConfig& config) -> std::unique_ptr<PluginObject> {
                           return std::make_unique<T>(config);
                         },
                         std::move(library)});
  }

  [[nodiscard]] const RegisteredPlugin* find(const std::string& kind, const std::string& name) const;
  [[nodiscard]] std::vector<const RegisteredPlugin*> of_kind(const std::string& kind) const;
  [[nodiscard]] std::vector<std::string> kinds() const;  // sorted, unique
  [[nodiscard]] const std::vector<RegisteredPlugin>& all() const { return plugins_; }

  // Makes an object; the result keeps the plugin's library loaded. Exceptions
  // from the plugin's constructor come back as gopla::Error (InputError stays one).
  [[nodiscard]] std::shared_ptr<PluginObject> create(const RegisteredPlugin& plugin,
                                                     const StageConfig& config) const;

 private:
  std::vector<RegisteredPlugin> plugins_;
};

// Handed to a library's entry function; records which library registered what.
class Registrar {
 public:
  Registrar(Registry& registry, std::string library, std::shared_ptr<const void> handle)
      : registry_(registry), library_(std::move(library)), handle_(std::move(handle)) {}

  template <typename T>
  void add() {
    add(T::describe(), [](const StageConfig& config) -> std::unique_ptr<PluginObject> {
      return std::make_unique<T>(config);
    });
  }
  void add(PluginDescriptor descriptor, PluginFactory factory);

  [[nodiscard]] int added() const { return added_; }

 private:
  Registry& registry_;
  std::string library_;
  std::shared_ptr<const void> handle_;
  int added_ = 0;
};

}  // namespace gopla
