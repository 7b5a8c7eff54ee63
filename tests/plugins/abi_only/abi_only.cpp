// Exports the ABI descriptor but no entry function: half a plugin.
#include <boost/dll/alias.hpp>

#include "gopla/kernel/abi.hpp"

namespace abi_only {

const GoplaAbiDescriptor* abi() {
  static const GoplaAbiDescriptor descriptor = gopla::make_abi_descriptor();
  return &descriptor;
}

}  // namespace abi_only

BOOST_DLL_ALIAS(abi_only::abi, gopla_plugin_abi_v1)
