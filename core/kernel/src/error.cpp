#include "gopla/kernel/error.hpp"

#include <algorithm>
#include <sstream>

namespace gopla {

std::string SourceLocation::str() const {
  std::ostringstream out;
  out << (file.empty() ? "<unknown>" : file) << ':' << std::max(line, 1) << ':' << std::max(column, 1);
  return out.str();
}

std::string Diagnostic::str() const {
  const char* label = severity == Severity::Error     ? "error"
                      : severity == Severity::Warning ? "warning"
                                                      : "note";
  return where.str() + ": " + label + ": " + message;
}

void Diagnostics::error(SourceLocation where, std::string message) {
  items_.push_back({Severity::Error, std::move(where), std::move(message)});
}

void Diagnostics::warning(SourceLocation where, std::string message) {
  items_.push_back({Severity::Warning, std::move(where), std::move(message)});
}

void Diagnostics::append(const Diagnostics& other) {
  items_.insert(items_.end(), other.items_.begin(), other.items_.end());
}

bool Diagnostics::has_errors() const {
  return error_count() > 0;
}

std::size_t Diagnostics::error_count() const {
  return static_cast<std::size_t>(std::count_if(
      items_.begin(), items_.end(), [](const Diagnostic& d) { return d.severity == Severity::Error; }));
}

std::string Diagnostics::str() const {
  std::string out;
  for (const auto& d : items_) out += d.str() + '\n';
  return out;
}

namespace {
std::string summarise(const Diagnostics& diagnostics) {
  std::string text = diagnostics.str();
  if (!text.empty() && text.back() == '\n') text.pop_back();
  return text.empty() ? "invalid pipeline" : text;
}
}  // namespace

ValidationError::ValidationError(Diagnostics diagnostics)
    : InputError(summarise(diagnostics)), diagnostics_(std::move(diagnostics)) {}

}  // namespace gopla
