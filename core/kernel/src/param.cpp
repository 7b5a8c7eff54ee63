#include "gopla/kernel/param.hpp"

#include <cmath>
#include <sstream>

namespace gopla {

const char* to_string(ParamType type) {
  switch (type) {
    case ParamType::Bool:
      return "bool";
    case ParamType::Int:
      return "int";
    case ParamType::Double:
      return "double";
    case ParamType::String:
      return "string";
    case ParamType::Path:
      return "path";
    case ParamType::Enum:
      return "enum";
    case ParamType::List:
      return "list";
  }
  return "?";
}

std::string Value::str() const {
  struct Printer {
    std::string operator()(bool v) const { return v ? "true" : "false"; }
    std::string operator()(std::int64_t v) const { return std::to_string(v); }
    std::string operator()(double v) const {
      std::ostringstream out;
      out << v;
      std::string s = out.str();
      // Keep doubles recognisable as doubles ("500.0", not "500").
      if (std::isfinite(v) && s.find_first_of(".e") == std::string::npos) s += ".0";
      return s;
    }
    std::string operator()(const std::string& v) const { return v; }
    std::string operator()(const ValueList& v) const {
      std::string s = "[";
      for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i].str();
      return s + "]";
    }
  };
  return std::visit(Printer{}, data);
}

namespace {
ParamSpec make(std::string name, ParamType type) {
  ParamSpec spec;
  spec.name = std::move(name);
  spec.type = type;
  return spec;
}
}  // namespace

ParamSpec ParamSpec::boolean(std::string name) {
  return make(std::move(name), ParamType::Bool);
}
ParamSpec ParamSpec::integer(std::string name) {
  return make(std::move(name), ParamType::Int);
}
ParamSpec ParamSpec::real(std::string name) {
  return make(std::move(name), ParamType::Double);
}
ParamSpec ParamSpec::string(std::string name) {
  return make(std::move(name), ParamType::String);
}
ParamSpec ParamSpec::path(std::string name) {
  return make(std::move(name), ParamType::Path);
}
ParamSpec ParamSpec::enumeration(std::string name, std::vector<std::string> choices) {
  ParamSpec spec = make(std::move(name), ParamType::Enum);
  spec.choices = std::move(choices);
  return spec;
}
ParamSpec ParamSpec::list(std::string name, ParamType element) {
  ParamSpec spec = make(std::move(name), ParamType::List);
  spec.element = element;
  return spec;
}

std::string ParamSpec::type_text() const {
  std::ostringstream out;
  if (type == ParamType::Enum) {
    out << "one of {";
    for (std::size_t i = 0; i < choices.size(); ++i) out << (i ? ", " : "") << choices[i];
    out << '}';
    return out.str();
  }
  if (type == ParamType::List) {
    out << "list of " << to_string(element);
  } else {
    out << to_string(type);
  }
  const bool integral = type == ParamType::Int || (type == ParamType::List && element == ParamType::Int);
  auto bound = [&](double v) {
    return integral ? std::to_string(static_cast<long long>(std::llround(v))) : Value(v).str();
  };
  if (min && max) {
    out << " in [" << bound(*min) << ", " << bound(*max) << ']';
  } else if (min) {
    out << " >= " << bound(*min);
  } else if (max) {
    out << " <= " << bound(*max);
  }
  return out.str();
}

const Value& Params::value(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end())
    throw Error("parameter '" + name + "' has no value (not declared, or optional and unset)");
  return it->second;
}

namespace {
// "an int", "a double", ...: what a value holds, as a message says it.
const char* held(const Value& v) {
  static const char* const names[] = {"a bool", "an int", "a double", "a string", "a list"};
  return names[v.data.index()];
}

// `wanted` with its article ("an int"): a plugin reading a parameter as a
// type its declaration does not give is the plugin's mistake, said so.
template <typename T>
const T& alternative(const Params& params, const std::string& name, const char* wanted) {
  const Value& v = params.value(name);
  if (const T* p = std::get_if<T>(&v.data)) return *p;
  throw Error("parameter '" + name + "' is read as " + wanted + " but holds " + held(v) + " (value " +
              v.str() + "): the plugin's get<T>() and its declaration disagree");
}

template <typename Element, typename Stored>
std::vector<Element> list_of(const Params& params, const std::string& name, const char* wanted) {
  std::vector<Element> out;
  for (const Value& item : alternative<ValueList>(params, name, "a list")) {
    if (const Stored* p = std::get_if<Stored>(&item.data)) {
      out.push_back(static_cast<Element>(*p));
    } else if constexpr (std::is_same_v<Element, double>) {
      if (const auto* i = std::get_if<std::int64_t>(&item.data)) {
        out.push_back(static_cast<double>(*i));
        continue;
      }
      throw Error("parameter '" + name + "' holds an element that is not " + wanted);
    } else {
      throw Error("parameter '" + name + "' holds an element that is not " + wanted);
    }
  }
  return out;
}
}  // namespace

template <>
bool Params::get<bool>(const std::string& name) const {
  return alternative<bool>(*this, name, "a bool");
}
template <>
std::int64_t Params::get<std::int64_t>(const std::string& name) const {
  return alternative<std::int64_t>(*this, name, "an int");
}
template <>
int Params::get<int>(const std::string& name) const {
  return static_cast<int>(alternative<std::int64_t>(*this, name, "an int"));
}
template <>
double Params::get<double>(const std::string& name) const {
  const Value& v = value(name);
  if (const auto* i = std::get_if<std::int64_t>(&v.data)) return static_cast<double>(*i);
  return alternative<double>(*this, name, "a double");
}
template <>
float Params::get<float>(const std::string& name) const {
  return static_cast<float>(get<double>(name));
}
template <>
std::string Params::get<std::string>(const std::string& name) const {
  return alternative<std::string>(*this, name, "a string");
}
template <>
std::filesystem::path Params::get<std::filesystem::path>(const std::string& name) const {
  return alternative<std::string>(*this, name, "a path");
}
template <>
std::vector<double> Params::get<std::vector<double>>(const std::string& name) const {
  return list_of<double, double>(*this, name, "a double");
}
template <>
std::vector<std::int64_t> Params::get<std::vector<std::int64_t>>(const std::string& name) const {
  return list_of<std::int64_t, std::int64_t>(*this, name, "an int");
}
template <>
std::vector<std::string> Params::get<std::vector<std::string>>(const std::string& name) const {
  return list_of<std::string, std::string>(*this, name, "a string");
}

}  // namespace gopla
