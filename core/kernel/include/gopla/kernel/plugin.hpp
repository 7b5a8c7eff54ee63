// Include this in a plugin library and write, once per library:
//
//   GOPLA_PLUGIN_LIBRARY(registrar) {
//     registrar.add<MyDetector>();
//     registrar.add<MyCostTerm>();
//   }
//
// It exports the two versioned entry points the loader looks for: the ABI
// descriptor and the registration function. Nothing is registered by static
// initialisers; exceptions thrown while registering never leave the library.
#pragma once

#include <cstdio>
#include <exception>

#include <boost/dll/alias.hpp>

#include "gopla/kernel/abi.hpp"
#include "gopla/kernel/registry.hpp"

#define GOPLA_PLUGIN_LIBRARY(registrar_name)                                     \
  static void gopla_register_plugins_(::gopla::Registrar& registrar_name);       \
  namespace gopla_plugin_entry_ {                                                \
  const GoplaAbiDescriptor* abi() {                                              \
    static const GoplaAbiDescriptor descriptor = ::gopla::make_abi_descriptor(); \
    return &descriptor;                                                          \
  }                                                                              \
  int entry(void* registrar, GoplaEntryError* error) noexcept {                  \
    try {                                                                        \
      gopla_register_plugins_(*static_cast<::gopla::Registrar*>(registrar));     \
      return 0;                                                                  \
    } catch (const std::exception& e) {                                          \
      std::snprintf(error->message, sizeof error->message, "%s", e.what());      \
    } catch (...) {                                                              \
      std::snprintf(error->message, sizeof error->message, "unknown exception"); \
    }                                                                            \
    return 1;                                                                    \
  }                                                                              \
  }                                                                              \
  BOOST_DLL_ALIAS(gopla_plugin_entry_::abi, gopla_plugin_abi_v1)                 \
  BOOST_DLL_ALIAS(gopla_plugin_entry_::entry, gopla_plugin_entry_v1)             \
  static void gopla_register_plugins_(::gopla::Registrar& registrar_name)
