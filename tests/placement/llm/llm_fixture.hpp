// Shared by the HTTP plugins' tests: the plugins loaded by path, the planted
// key, and the check that it never leaves the plugin.
#pragma once

#include <cstdlib>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "gopla/kernel/plugin_loader.hpp"
#include "gopla/kernel/registry.hpp"

namespace gopla::test {

// A fake key planted in the environment: it must reach the server's
// Authorization header and nothing else (results, errors, logs).
inline constexpr const char* kKeyVariable = "GOPLA_TEST_LLM_KEY";
inline constexpr const char* kPlantedKey = "sk-planted-7f3a9c1e5b2d-DO-NOT-LEAK";

inline const Registry& llm_registry() {
  static Registry registry;
  static const bool loaded = [] {
    ::setenv(kKeyVariable, kPlantedKey, 1);
    PluginLoader loader(registry);
    loader.load_file(GOPLA_OPENAI_PLUGIN);
    loader.load_file(GOPLA_HTTP_OPEN_VOCAB_PLUGIN);
    loader.load_file(GOPLA_GT_INSTANCES_PLUGIN);
    // openai's nested fallback (rule_based) and its nested reference translator, from the registry.
    loader.load_file(GOPLA_RULE_BASED_PLUGIN);
    loader.load_file(GOPLA_REFERENCE_PLUGIN);
    return true;
  }();
  (void)loaded;
  return registry;
}

// Stage params as a YAML flow map.
using Extra = std::map<std::string, std::string>;
inline std::string flow_map(const Extra& params) {
  std::string s;
  for (const auto& [k, v] : params) s += (s.empty() ? "{" : ", ") + k + ": " + v;
  return s + "}";
}

#define EXPECT_NO_KEY(text) \
  EXPECT_EQ(std::string(text).find(::gopla::test::kPlantedKey), std::string::npos) << (text)

}  // namespace gopla::test
