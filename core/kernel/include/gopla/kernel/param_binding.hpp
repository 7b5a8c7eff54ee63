// Each plugin parameter declared once: its ParamSpec (name, type, default,
// range, doc: what the descriptor, the schema and `gopla plugins` show)
// bound to the field of the plugin's options struct that receives its value.
// The descriptor and the constructor then read the same declaration, so a
// name cannot be spelled twice, nor read with another type than declared.
//
//   struct Options {
//     int hypotheses = 80;
//     double gap = 0.03;
//     std::optional<std::filesystem::path> model;  // no default: unset stays empty
//   };
//   static const ParamBindings<Options>& bindings() {
//     static const auto b = ParamBindings<Options>()
//         .bind(&Options::hypotheses, ParamSpec::integer("hypotheses").def(80).range(1,
//         10000).describe("poses")) .bind(&Options::gap, ParamSpec::real("gap").def(0.03).describe("free
//         space (m)")) .bind(&Options::model, ParamSpec::path("model").describe("optional model file"));
//     return b;
//   }
//   static PluginDescriptor describe() { return bindings().declare(describe_kind("mine", "1.0.0", "...")); }
//   explicit Mine(const StageConfig& config) : options_(bindings().read(config.params)) {}
//
// Field types: bool, int, std::int64_t, double, float, std::string (string and
// enum parameters), std::filesystem::path, std::vector of double, int,
// std::int64_t or std::string, and std::optional of any of these. A field
// whose type does not fit its ParamSpec's is a programming error: bind()
// throws std::logic_error naming the parameter (when the plugin registers).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "gopla/kernel/descriptor.hpp"
#include "gopla/kernel/param.hpp"

namespace gopla {

namespace param_binding_detail {

template <typename T>
struct Unwrapped {
  using type = T;
  static constexpr bool optional = false;
};
template <typename T>
struct Unwrapped<std::optional<T>> {
  using type = T;
  static constexpr bool optional = true;
};

// Whether a field of type T can hold a parameter declared as `spec`.
template <typename T>
[[nodiscard]] bool fits(const ParamSpec& spec) {
  switch (spec.type) {
    case ParamType::Bool:
      return std::is_same_v<T, bool>;
    case ParamType::Int:
      return std::is_same_v<T, int> || std::is_same_v<T, std::int64_t>;
    case ParamType::Double:
      return std::is_same_v<T, double> || std::is_same_v<T, float>;
    case ParamType::String:
    case ParamType::Enum:
      return std::is_same_v<T, std::string>;
    case ParamType::Path:
      return std::is_same_v<T, std::filesystem::path>;
    case ParamType::List:
      switch (spec.element) {
        case ParamType::Int:
          return std::is_same_v<T, std::vector<std::int64_t>> || std::is_same_v<T, std::vector<int>>;
        case ParamType::Double:
          return std::is_same_v<T, std::vector<double>>;
        case ParamType::String:
        case ParamType::Enum:
          return std::is_same_v<T, std::vector<std::string>>;
        default:
          return false;
      }
  }
  return false;
}

template <typename T>
[[nodiscard]] T read_as(const Params& params, const std::string& name) {
  if constexpr (std::is_same_v<T, std::vector<int>>) {
    const auto wide = params.get<std::vector<std::int64_t>>(name);
    return T(wide.begin(), wide.end());
  } else {
    return params.get<T>(name);
  }
}

}  // namespace param_binding_detail

template <typename Options>
class ParamBindings {
 public:
  // Declares `spec` and binds it to `field`. Throws std::logic_error when the
  // field's type cannot hold the declared type, or the name is bound twice.
  template <typename Field>
  ParamBindings& bind(Field Options::*field, ParamSpec spec) {
    using Value = typename param_binding_detail::Unwrapped<Field>::type;
    if (!param_binding_detail::fits<Value>(spec))
      throw std::logic_error("parameter '" + spec.name + "' is declared " + spec.type_text() +
                             " but bound to a field of another type");
    check_new(spec.name);
    const std::string name = spec.name;
    setters_.push_back([field, name](const Params& params, Options& out) {
      if (!params.has(name)) return;  // optional without a default, not set: the field keeps its value
      out.*field = param_binding_detail::read_as<Value>(params, name);
    });
    specs_.push_back(std::move(spec));
    return *this;
  }

  // Declares `spec` with a setter, for a value that is converted on its way
  // in (an enum to a flag, an int to a seed) or lands in a nested struct:
  //   .bind_with<std::string>(ParamSpec::enumeration("on_unsatisfiable", {...}),
  //                           [](Options& o, const std::string& v) { o.strict = v == "infeasible"; })
  // T is the value's type as declared (the field types above); same checks as bind().
  template <typename T, typename Setter>
  ParamBindings& bind_with(ParamSpec spec, Setter set) {
    if (!param_binding_detail::fits<T>(spec))
      throw std::logic_error("parameter '" + spec.name + "' is declared " + spec.type_text() +
                             " but read as another type");
    check_new(spec.name);
    const std::string name = spec.name;
    setters_.push_back([set, name](const Params& params, Options& out) {
      if (params.has(name)) set(out, param_binding_detail::read_as<T>(params, name));
    });
    specs_.push_back(std::move(spec));
    return *this;
  }

  // Declares every parameter of `group` (a set shared by several plugins),
  // read into the member `part` of these options.
  template <typename Part>
  ParamBindings& include(Part Options::*part, const ParamBindings<Part>& group) {
    for (const ParamSpec& spec : group.specs()) check_new(spec.name);
    for (const ParamSpec& spec : group.specs()) specs_.push_back(spec);
    setters_.push_back(
        [part, group](const Params& params, Options& out) { out.*part = group.read(params, out.*part); });
    return *this;
  }

  // `descriptor` with every bound parameter appended, in binding order.
  [[nodiscard]] PluginDescriptor declare(PluginDescriptor descriptor) const {
    for (const ParamSpec& spec : specs_) descriptor.param(spec);
    return descriptor;
  }

  // The options with every set parameter's value; fields of parameters that
  // are unset (optional, no default) keep `defaults`' values.
  [[nodiscard]] Options read(const Params& params, Options defaults = {}) const {
    for (const auto& set : setters_) set(params, defaults);
    return defaults;
  }

  [[nodiscard]] const std::vector<ParamSpec>& specs() const { return specs_; }

 private:
  void check_new(const std::string& name) const {
    for (const ParamSpec& s : specs_)
      if (s.name == name) throw std::logic_error("parameter '" + name + "' is bound twice");
  }

  std::vector<ParamSpec> specs_;
  std::vector<std::function<void(const Params&, Options&)>> setters_;
};

}  // namespace gopla
