// Finds and loads plugin libraries into a Registry.
//
// Search order: the built-in folder (gopla/plugins beside libgopla_kernel.so),
// then GOPLA_PLUGIN_PATH (colon-separated), then folders given by the caller
// (--plugin-path). Scanning a folder skips, with a warning, any .so that does
// not export the gopla entry points; loading a file by name makes that an error.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "gopla/kernel/abi.hpp"
#include "gopla/kernel/registry.hpp"

namespace gopla {

// Why an ABI descriptor is refused, or an empty string when it is compatible.
[[nodiscard]] std::string abi_mismatch(const GoplaAbiDescriptor& kernel, const GoplaAbiDescriptor& plugin);

class PluginLoader {
 public:
  using WarningSink = std::function<void(const std::string&)>;

  explicit PluginLoader(Registry& registry, WarningSink warn = {});

  // Loads one library; throws InputError naming the file and what did not match.
  void load_file(const std::filesystem::path& library);

  // Loads every *.so in a folder (not recursive). Foreign libraries are skipped
  // with a warning; broken gopla plugins are reported as warnings too, so one
  // bad library does not take the others down. A missing folder is a warning.
  void load_directory(const std::filesystem::path& folder);

  // The built-in folder, then $GOPLA_PLUGIN_PATH, then `extra` (each a folder or a .so file).
  void load_search_path(const std::vector<std::filesystem::path>& extra = {});

  [[nodiscard]] const std::vector<std::filesystem::path>& loaded() const { return loaded_; }

  // gopla/plugins beside libgopla_kernel.so (install::plugin_directory()),
  // whichever program loaded it.
  [[nodiscard]] static std::filesystem::path builtin_directory();
  // Folders in the order load_search_path would use them.
  [[nodiscard]] static std::vector<std::filesystem::path> search_path(
      const std::vector<std::filesystem::path>& extra = {});

 private:
  void warn(const std::string& message) const;

  Registry& registry_;
  WarningSink warn_;
  std::vector<std::filesystem::path> loaded_;
};

}  // namespace gopla
