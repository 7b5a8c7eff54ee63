// The binary contract between the kernel and plugin libraries. Everything here
// is plain C so that it can be read before any C++ object crosses the boundary.
#pragma once

#include <cstdint>

// Bump the major version for any change of a class layout, virtual table or
// signature that plugins see; bump the minor version for additions only.
#define GOPLA_ABI_MAJOR 2
#define GOPLA_ABI_MINOR 0

// The exported names of the two entry points of a plugin library (Boost.DLL aliases).
// Their "v1" is the version of this descriptor protocol, not of the ABI: they
// stay, so that the loader can read an older library's descriptor and say which
// ABI it was built for.
#define GOPLA_ABI_SYMBOL "gopla_plugin_abi_v1"
#define GOPLA_ENTRY_SYMBOL "gopla_plugin_entry_v1"

extern "C" {

enum { GOPLA_ABI_MAGIC = 0x474F504C };  // "GOPL"

// Describes how a library was built. Filled by GOPLA_PLUGIN_LIBRARY from the
// compiler's own macros; the loader compares it with the kernel's before it
// calls anything else in the library.
struct GoplaAbiDescriptor {
  std::uint32_t magic;         // GOPLA_ABI_MAGIC
  std::uint32_t struct_size;   // sizeof(GoplaAbiDescriptor)
  std::uint32_t abi_major;     // GOPLA_ABI_MAJOR the plugin was built against
  std::uint32_t abi_minor;     // GOPLA_ABI_MINOR the plugin was built against
  std::uint32_t cxx_standard;  // __cplusplus / 100 (e.g. 2020)
  std::uint32_t cxx11_string;  // _GLIBCXX_USE_CXX11_ABI (1 = new std::string layout)
  std::uint32_t debug_stdlib;  // 1 if built with _GLIBCXX_DEBUG (different layouts)
  char compiler[64];           // e.g. "GNU 12.2.0", "Clang 14.0.6"
  char stdlib[32];             // "libstdc++ 12" or "libc++ 14000"
  char cxx_abi[16];            // "itanium" or "msvc"
};

// Buffer into which a failing entry function writes its message.
struct GoplaEntryError {
  char message[1024];
};

using GoplaAbiFunction = const GoplaAbiDescriptor* (*)();
// Returns 0 on success; otherwise writes a message into `error`. Never throws.
using GoplaEntryFunction = int (*)(void* registrar, GoplaEntryError* error);

}  // extern "C"

namespace gopla {

// The descriptor of the code being compiled right now: the kernel calls it for
// itself, GOPLA_PLUGIN_LIBRARY for the plugin.
inline GoplaAbiDescriptor make_abi_descriptor() {
  GoplaAbiDescriptor d{};
  d.magic = GOPLA_ABI_MAGIC;
  d.struct_size = sizeof(GoplaAbiDescriptor);
  d.abi_major = GOPLA_ABI_MAJOR;
  d.abi_minor = GOPLA_ABI_MINOR;
  d.cxx_standard = static_cast<std::uint32_t>(__cplusplus / 100);
#if defined(_GLIBCXX_USE_CXX11_ABI)
  d.cxx11_string = _GLIBCXX_USE_CXX11_ABI;
#else
  d.cxx11_string = 1;
#endif
#if defined(_GLIBCXX_DEBUG)
  d.debug_stdlib = 1;
#endif
  auto copy = [](char* dst, std::size_t n, const char* src) {
    std::size_t i = 0;
    for (; i + 1 < n && src[i] != '\0'; ++i) dst[i] = src[i];
    dst[i] = '\0';
  };
#if defined(__clang__)
  copy(d.compiler, sizeof d.compiler, "Clang " __clang_version__);
#elif defined(__GNUC__)
  copy(d.compiler, sizeof d.compiler, "GNU " __VERSION__);
#else
  copy(d.compiler, sizeof d.compiler, "unknown");
#endif
#if defined(_LIBCPP_VERSION)
  copy(d.stdlib, sizeof d.stdlib, "libc++");
#elif defined(__GLIBCXX__)
  copy(d.stdlib, sizeof d.stdlib, "libstdc++");
#else
  copy(d.stdlib, sizeof d.stdlib, "unknown");
#endif
#if defined(_MSC_VER)
  copy(d.cxx_abi, sizeof d.cxx_abi, "msvc");
#else
  copy(d.cxx_abi, sizeof d.cxx_abi, "itanium");
#endif
  return d;
}

}  // namespace gopla
