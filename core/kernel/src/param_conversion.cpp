// Raw YAML values typed against a parameter's declaration (ParamSpec,
// gopla/kernel/param.hpp): the conversion and range checks of resolve().
#include <algorithm>
#include <charconv>
#include <cmath>

#include "resolved_pipeline.hpp"
#include "suggestions.hpp"

namespace gopla::detail {

namespace fs = std::filesystem;

namespace {

bool parse_bool(const RawValue& raw, bool& out) {
  if (raw.form != RawValue::Form::Scalar || raw.quoted) return false;
  std::string s = raw.scalar;
  std::transform(s.begin(), s.end(), s.begin(), ::tolower);
  if (s == "true" || s == "false") {
    out = s == "true";
    return true;
  }
  return false;
}

bool parse_int(const RawValue& raw, std::int64_t& out) {
  if (raw.form != RawValue::Form::Scalar || raw.quoted || raw.scalar.empty()) return false;
  const char* begin = raw.scalar.data();
  const char* end = begin + raw.scalar.size();
  if (*begin == '+') ++begin;
  auto [ptr, ec] = std::from_chars(begin, end, out);
  return ec == std::errc() && ptr == end;
}

bool parse_double(const RawValue& raw, double& out) {
  if (raw.form != RawValue::Form::Scalar || raw.quoted || raw.scalar.empty()) return false;
  std::string s = raw.scalar;
  if (s == ".inf" || s == "+.inf") {
    out = HUGE_VAL;
    return true;
  }
  if (s == "-.inf") {
    out = -HUGE_VAL;
    return true;
  }
  const char* begin = s.data();
  const char* end = begin + s.size();
  if (*begin == '+') ++begin;
  auto [ptr, ec] = std::from_chars(begin, end, out);
  return ec == std::errc() && ptr == end && !std::isnan(out);
}

// Converts a scalar to one element type (no lists of lists).
bool convert_scalar(const RawValue& raw, ParamType type, const ParamSpec& spec, Value& out,
                    std::string& why) {
  switch (type) {
    case ParamType::Bool: {
      bool b = false;
      if (!parse_bool(raw, b)) return why = "expected true or false", false;
      out = b;
      return true;
    }
    case ParamType::Int: {
      std::int64_t i = 0;
      if (!parse_int(raw, i)) return why = "expected an integer", false;
      out = i;
      return true;
    }
    case ParamType::Double: {
      double d = 0;
      if (!parse_double(raw, d)) return why = "expected a number", false;
      out = d;
      return true;
    }
    case ParamType::String:
      if (raw.form != RawValue::Form::Scalar) return why = "expected a string", false;
      out = raw.scalar;
      return true;
    case ParamType::Path: {
      if (raw.form != RawValue::Form::Scalar || raw.scalar.empty()) {
        return why = "expected a file path", false;
      }
      fs::path p = raw.scalar;
      if (p.is_relative() && !raw.base_dir.empty()) p = raw.base_dir / p;
      out = p.lexically_normal().string();
      return true;
    }
    case ParamType::Enum:
      if (raw.form != RawValue::Form::Scalar ||
          std::find(spec.choices.begin(), spec.choices.end(), raw.scalar) == spec.choices.end()) {
        why = "expected one of " + join(spec.choices);
        return false;
      }
      out = raw.scalar;
      return true;
    case ParamType::List:
      why = "lists of lists are not supported";
      return false;
  }
  return false;
}

bool in_range(const Value& v, const ParamSpec& spec) {
  double x = 0;
  if (const auto* i = std::get_if<std::int64_t>(&v.data)) {
    x = static_cast<double>(*i);
  } else if (const auto* d = std::get_if<double>(&v.data)) {
    x = *d;
  } else {
    return true;
  }
  return (!spec.min || x >= *spec.min) && (!spec.max || x <= *spec.max);
}

}  // namespace

bool convert_value(const RawValue& raw, const ParamSpec& spec, const std::string& owner, Value& out,
                   Diagnostics& diagnostics) {
  auto fail = [&](const std::string& why) {
    diagnostics.error(raw.where, owner + ": parameter '" + spec.name + "' must be " + spec.type_text() +
                                     " (" + why + ", got " + raw.describe() + ")");
    return false;
  };
  std::string why;
  if (spec.type == ParamType::List) {
    if (raw.form != RawValue::Form::Sequence) return fail("expected a list like [a, b]");
    ValueList items;
    for (const RawValue& item : raw.items) {
      Value v;
      if (!convert_scalar(item, spec.element, spec, v, why)) {
        diagnostics.error(item.where, owner + ": element of '" + spec.name + "' must be " +
                                          to_string(spec.element) + " (" + why + ", got " + item.describe() +
                                          ")");
        return false;
      }
      if (!in_range(v, spec)) {
        diagnostics.error(item.where, owner + ": element " + v.str() + " of '" + spec.name +
                                          "' is out of range: must be " + spec.type_text());
        return false;
      }
      items.push_back(std::move(v));
    }
    out = std::move(items);
    return true;
  }
  if (!convert_scalar(raw, spec.type, spec, out, why)) return fail(why);
  if (!in_range(out, spec)) {
    diagnostics.error(raw.where, owner + ": parameter '" + spec.name + "' = " + out.str() +
                                     " is out of range: must be " + spec.type_text());
    return false;
  }
  return true;
}

}  // namespace gopla::detail
