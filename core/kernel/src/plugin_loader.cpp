#include "gopla/kernel/plugin_loader.hpp"

#include "gopla/kernel/install_paths.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>

#include <unistd.h>

#include <boost/dll/library_info.hpp>
#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>

namespace gopla {

namespace fs = std::filesystem;

std::string abi_mismatch(const GoplaAbiDescriptor& kernel, const GoplaAbiDescriptor& plugin) {
  if (plugin.magic != GOPLA_ABI_MAGIC) return "ABI descriptor has a wrong magic number";
  if (plugin.abi_major != kernel.abi_major) {
    return "built for gopla ABI " + std::to_string(plugin.abi_major) + "." +
           std::to_string(plugin.abi_minor) + ", this kernel has ABI " + std::to_string(kernel.abi_major) +
           "." + std::to_string(kernel.abi_minor);
  }
  if (plugin.abi_minor > kernel.abi_minor) {
    return "built for a newer gopla ABI " + std::to_string(plugin.abi_major) + "." +
           std::to_string(plugin.abi_minor) + " than this kernel's " + std::to_string(kernel.abi_major) +
           "." + std::to_string(kernel.abi_minor);
  }
  if (std::strncmp(plugin.stdlib, kernel.stdlib, sizeof plugin.stdlib) != 0) {
    return std::string("built with standard library ") + plugin.stdlib + ", the kernel with " + kernel.stdlib;
  }
  if (std::strncmp(plugin.cxx_abi, kernel.cxx_abi, sizeof plugin.cxx_abi) != 0) {
    return std::string("built for the ") + plugin.cxx_abi + " C++ ABI (compiler " + plugin.compiler +
           "), the kernel for " + kernel.cxx_abi;
  }
  if (plugin.cxx11_string != kernel.cxx11_string) {
    return "built with _GLIBCXX_USE_CXX11_ABI=" + std::to_string(plugin.cxx11_string) + ", the kernel with " +
           std::to_string(kernel.cxx11_string);
  }
  if (plugin.debug_stdlib != kernel.debug_stdlib) {
    return std::string("built ") + (plugin.debug_stdlib ? "with" : "without") +
           " _GLIBCXX_DEBUG, the kernel " + (kernel.debug_stdlib ? "with" : "without") + " it";
  }
  if (plugin.cxx_standard < 2020) {
    return "built as C++" + std::to_string(plugin.cxx_standard % 100) + ", gopla needs C++20";
  }
  return {};
}

PluginLoader::PluginLoader(Registry& registry, WarningSink warn)
    : registry_(registry), warn_(std::move(warn)) {}

void PluginLoader::warn(const std::string& message) const {
  if (warn_) {
    warn_(message);
  } else {
    std::cerr << "gopla: warning: " << message << '\n';
  }
}

namespace {

// Reads the exported symbols without loading the library, so that a foreign
// library's initialisers never run. Empty optional: not a readable ELF file.
std::optional<std::vector<std::string>> exported_symbols(const fs::path& file, std::string& why) {
  try {
    boost::dll::library_info info(file);
    std::vector<std::string> names = info.symbols();
    return names;
  } catch (const std::exception& e) {
    why = e.what();
    return std::nullopt;
  }
}

// Empty when `file` can be read; else why not ("Permission denied"), which
// Boost.DLL would report only as a failed iostream.
std::string unreadable(const fs::path& file) {
  if (::access(file.c_str(), R_OK) == 0) return {};
  return std::strerror(errno);
}

bool has_symbol(const std::vector<std::string>& names, const char* symbol) {
  return std::find(names.begin(), names.end(), symbol) != names.end();
}

}  // namespace

void PluginLoader::load_file(const fs::path& library) {
  const std::string name = library.string();
  std::error_code ec;
  if (!fs::exists(library, ec)) throw InputError(name + ": plugin library not found");
  if (!fs::is_regular_file(library, ec)) throw InputError(name + ": not a regular file");
  const fs::path canonical = fs::canonical(library, ec);
  if (std::find(loaded_.begin(), loaded_.end(), canonical) != loaded_.end()) return;

  if (const std::string why = unreadable(library); !why.empty()) {
    throw InputError(name + ": cannot read the plugin library: " + why);
  }
  std::string why;
  auto symbols = exported_symbols(library, why);
  if (!symbols) throw InputError(name + ": not a shared library (" + why + ")");
  if (!has_symbol(*symbols, GOPLA_ABI_SYMBOL)) {
    throw InputError(name + ": not a gopla plugin: it does not export " GOPLA_ABI_SYMBOL);
  }
  if (!has_symbol(*symbols, GOPLA_ENTRY_SYMBOL)) {
    throw InputError(name + ": not a gopla plugin: it exports " GOPLA_ABI_SYMBOL
                            " but not " GOPLA_ENTRY_SYMBOL);
  }

  auto lib = std::make_shared<boost::dll::shared_library>();
  try {
    // Resolve every symbol now: a missing dependency is an error here, not a crash later.
    lib->load(library, boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  } catch (const std::exception& e) {
    throw InputError(name + ": cannot load: " + e.what());
  }

  const GoplaAbiDescriptor kernel_abi = make_abi_descriptor();
  const GoplaAbiDescriptor* plugin_abi = nullptr;
  try {
    auto abi_fn = lib->get_alias<const GoplaAbiDescriptor*()>(GOPLA_ABI_SYMBOL);
    plugin_abi = abi_fn();
  } catch (const std::exception& e) {
    throw InputError(name + ": cannot read the ABI descriptor: " + e.what());
  }
  if (plugin_abi == nullptr) throw InputError(name + ": ABI descriptor is null");
  if (plugin_abi->magic != GOPLA_ABI_MAGIC ||
      plugin_abi->struct_size < offsetof(GoplaAbiDescriptor, compiler)) {
    throw InputError(name + ": ABI mismatch: not a gopla ABI descriptor (wrong magic or size)");
  }
  if (std::string mismatch = abi_mismatch(kernel_abi, *plugin_abi); !mismatch.empty()) {
    throw InputError(name + ": ABI mismatch: " + mismatch);
  }

  auto entry = lib->get_alias<int(void*, GoplaEntryError*)>(GOPLA_ENTRY_SYMBOL);
  // Register into a scratch registry first so that a failing library adds nothing.
  Registry scratch;
  Registrar registrar(scratch, canonical.string(), lib);
  GoplaEntryError error{};
  if (entry(&registrar, &error) != 0) {
    throw InputError(name + ": plugin registration failed: " + error.message);
  }
  if (registrar.added() == 0) warn(name + ": gopla plugin library registered no plugins");
  for (const auto& p : scratch.all()) {
    if (const auto* existing = registry_.find(p.descriptor.kind, p.descriptor.name)) {
      throw InputError(name + ": " + p.descriptor.kind + " plugin '" + p.descriptor.name +
                       "' is already registered by " + existing->library);
    }
  }
  for (const auto& p : scratch.all()) registry_.add(p);
  loaded_.push_back(canonical);
}

void PluginLoader::load_directory(const fs::path& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) {
    warn("plugin folder " + folder.string() + " does not exist");
    return;
  }
  std::vector<fs::path> libraries;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    if (entry.is_regular_file(ec) && entry.path().extension() == ".so") {
      libraries.push_back(entry.path());
    }
  }
  std::sort(libraries.begin(), libraries.end());  // deterministic order
  for (const auto& file : libraries) {
    if (const std::string cannot = unreadable(file); !cannot.empty()) {
      warn("skipping " + file.string() + ": cannot read it: " + cannot);
      continue;
    }
    std::string why;
    auto symbols = exported_symbols(file, why);
    if (!symbols || !has_symbol(*symbols, GOPLA_ABI_SYMBOL)) {
      warn("skipping " + file.string() + ": not a gopla plugin");
      continue;
    }
    try {
      load_file(file);
    } catch (const std::exception& e) {
      warn(std::string("skipping ") + e.what());
    }
  }
}

fs::path PluginLoader::builtin_directory() {
  return install::plugin_directory();
}

std::vector<fs::path> PluginLoader::search_path(const std::vector<fs::path>& extra) {
  std::vector<fs::path> path;
  if (auto builtin = builtin_directory(); !builtin.empty()) path.push_back(builtin);
  if (const char* env = std::getenv("GOPLA_PLUGIN_PATH"); env != nullptr) {
    std::string list = env;
    std::size_t start = 0;
    while (start <= list.size()) {
      std::size_t end = list.find(':', start);
      if (end == std::string::npos) end = list.size();
      if (end > start) path.emplace_back(list.substr(start, end - start));
      start = end + 1;
    }
  }
  path.insert(path.end(), extra.begin(), extra.end());
  return path;
}

void PluginLoader::load_search_path(const std::vector<fs::path>& extra) {
  const auto path = search_path(extra);
  for (std::size_t i = 0; i < path.size(); ++i) {
    const fs::path& entry = path[i];
    std::error_code ec;
    const bool explicit_entry = i >= path.size() - extra.size();
    if (fs::is_regular_file(entry, ec)) {
      load_file(entry);  // a file named explicitly must load
    } else if (fs::is_directory(entry, ec)) {
      load_directory(entry);
    } else if (explicit_entry) {
      throw InputError(entry.string() + ": plugin path does not exist");
    } else if (i != 0) {
      warn("GOPLA_PLUGIN_PATH entry " + entry.string() + " does not exist");
    }
  }
}

}  // namespace gopla
