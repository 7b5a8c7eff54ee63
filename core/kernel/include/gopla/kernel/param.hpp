// Typed plugin parameters: the declaration (ParamSpec, part of a descriptor)
// and the validated values a stage is constructed with (Params).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "gopla/kernel/error.hpp"

namespace gopla {

enum class ParamType : std::uint8_t { Bool, Int, Double, String, Path, Enum, List };

[[nodiscard]] const char* to_string(ParamType type);

// A parameter value after validation. Paths are stored resolved (relative to
// the YAML file that set them); enums as their string.
struct Value;
using ValueList = std::vector<Value>;
struct Value {
  std::variant<bool, std::int64_t, double, std::string, ValueList> data;

  Value() = default;
  Value(bool v) : data(v) {}                      // NOLINT(google-explicit-constructor)
  Value(int v) : data(std::int64_t{v}) {}         // NOLINT(google-explicit-constructor)
  Value(std::int64_t v) : data(v) {}              // NOLINT(google-explicit-constructor)
  Value(double v) : data(v) {}                    // NOLINT(google-explicit-constructor)
  Value(const char* v) : data(std::string(v)) {}  // NOLINT(google-explicit-constructor)
  Value(std::string v) : data(std::move(v)) {}    // NOLINT(google-explicit-constructor)
  Value(ValueList v) : data(std::move(v)) {}      // NOLINT(google-explicit-constructor)

  [[nodiscard]] std::string str() const;  // YAML-like rendering for messages and docs
  friend bool operator==(const Value&, const Value&) = default;
};

// Declaration of one parameter. Built fluently:
//   ParamSpec::integer("hypotheses").def(80).range(1, 10000).doc("poses sampled")
struct ParamSpec {
  std::string name;
  ParamType type = ParamType::String;
  ParamType element = ParamType::String;  // for List
  std::optional<Value> default_value;     // absent and !required: the stage sees no value
  std::optional<double> min, max;         // inclusive, for Int/Double (List: each element)
  std::vector<std::string> choices;       // for Enum
  std::string doc;
  bool required = false;

  static ParamSpec boolean(std::string name);
  static ParamSpec integer(std::string name);
  static ParamSpec real(std::string name);
  static ParamSpec string(std::string name);
  static ParamSpec path(std::string name);
  static ParamSpec enumeration(std::string name, std::vector<std::string> choices);
  static ParamSpec list(std::string name, ParamType element);

  ParamSpec& def(Value v) {
    default_value = std::move(v);
    return *this;
  }
  ParamSpec& range(double lo, double hi) {
    min = lo;
    max = hi;
    return *this;
  }
  ParamSpec& at_least(double lo) {
    min = lo;
    return *this;
  }
  ParamSpec& describe(std::string text) {
    doc = std::move(text);
    return *this;
  }
  ParamSpec& mandatory() {
    required = true;
    return *this;
  }

  // "int in [1, 10000]", "enum {a, b}", "list of double" — for messages and docs.
  [[nodiscard]] std::string type_text() const;
};

// Validated parameter values of one stage. A stage reads only declared
// parameters; asking for an undeclared one is a programming error (throws).
class Params {
 public:
  Params() = default;
  explicit Params(std::map<std::string, Value> values) : values_(std::move(values)) {}

  [[nodiscard]] bool has(const std::string& name) const { return values_.count(name) != 0; }
  [[nodiscard]] const Value& value(const std::string& name) const;
  [[nodiscard]] const std::map<std::string, Value>& all() const { return values_; }

  template <typename T>
  [[nodiscard]] T get(const std::string& name) const;

  // Value of an optional parameter, or `fallback` when it was not set.
  template <typename T>
  [[nodiscard]] T get_or(const std::string& name, T fallback) const {
    return has(name) ? get<T>(name) : fallback;
  }

  void set(const std::string& name, Value v) { values_[name] = std::move(v); }

 private:
  std::map<std::string, Value> values_;
};

template <>
bool Params::get<bool>(const std::string& name) const;
template <>
std::int64_t Params::get<std::int64_t>(const std::string& name) const;
template <>
int Params::get<int>(const std::string& name) const;
template <>
double Params::get<double>(const std::string& name) const;
template <>
float Params::get<float>(const std::string& name) const;
template <>
std::string Params::get<std::string>(const std::string& name) const;
template <>
std::filesystem::path Params::get<std::filesystem::path>(const std::string& name) const;
template <>
std::vector<double> Params::get<std::vector<double>>(const std::string& name) const;
template <>
std::vector<std::int64_t> Params::get<std::vector<std::int64_t>>(const std::string& name) const;
template <>
std::vector<std::string> Params::get<std::vector<std::string>>(const std::string& name) const;

}  // namespace gopla
