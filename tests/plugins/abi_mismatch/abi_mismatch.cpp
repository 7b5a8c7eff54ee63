// Exports both entry points by hand, as GOPLA_PLUGIN_LIBRARY does, but with a
// descriptor claiming kernel ABI 999: the loader must refuse it before it
// calls the entry function.
#include <cstdio>

#include <boost/dll/alias.hpp>

#include "gopla/kernel/abi.hpp"

namespace abi_mismatch {

const GoplaAbiDescriptor* abi() {
  static const GoplaAbiDescriptor descriptor = [] {
    GoplaAbiDescriptor d = gopla::make_abi_descriptor();
    d.abi_major = 999;
    return d;
  }();
  return &descriptor;
}

int entry(void* /*registrar*/, GoplaEntryError* error) noexcept {
  std::snprintf(error->message, sizeof error->message, "%s",
                "the entry of a library with the wrong ABI was called");
  return 1;
}

}  // namespace abi_mismatch

BOOST_DLL_ALIAS(abi_mismatch::abi, gopla_plugin_abi_v1)
BOOST_DLL_ALIAS(abi_mismatch::entry, gopla_plugin_entry_v1)
