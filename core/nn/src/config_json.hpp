// Reading model configurations from JSON with errors that name the field.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "gopla/kernel/error.hpp"

namespace gopla::nn {

// `j[key]` into `value` when present; InputError naming `what`.`key` when it
// has the wrong type or is not positive (every size of a model config is).
template <typename T>
void read_field(const nlohmann::json& j, const char* key, T& value, const std::string& what) {
  if (!j.contains(key)) return;
  try {
    value = j.at(key).get<T>();
  } catch (const nlohmann::json::exception&) {
    const char* expected = std::is_same_v<T, std::string> ? "string"
                           : std::is_integral_v<T>        ? "whole number"
                                                          : "number";
    throw InputError(what + "." + key + ": expected a " + expected + ", got " + j.at(key).dump());
  }
  if constexpr (std::is_arithmetic_v<T>) {
    if (!(value > T{0})) throw InputError(what + "." + key + ": must be positive, got " + j.at(key).dump());
  }
}

// InputError naming the first key of `j` that is not in `known`.
void reject_unknown(const nlohmann::json& j, std::initializer_list<const char*> known,
                    const std::string& what);

}  // namespace gopla::nn
