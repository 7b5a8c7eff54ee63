// Errors and diagnostics shared by every layer. Exit codes of the `gopla`
// command follow the error class: InputError -> 2, any other Error -> 1.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace gopla {

// Where a value came from: a file position (1-based) or a command-line argument.
struct SourceLocation {
  std::string file;  // path as given, or "command-line"
  int line = 0;      // 1-based; 0 = unknown
  int column = 0;    // 1-based; 0 = unknown

  [[nodiscard]] std::string str() const;  // "FILE:LINE:COL"
  [[nodiscard]] bool known() const { return line > 0; }
};

enum class Severity : std::uint8_t { Error, Warning, Note };

// One finding of the pipeline validator, printed as `FILE:LINE:COL: error: MESSAGE`.
struct Diagnostic {
  Severity severity = Severity::Error;
  SourceLocation where;
  std::string message;

  [[nodiscard]] std::string str() const;
};

class Diagnostics {
 public:
  void error(SourceLocation where, std::string message);
  void warning(SourceLocation where, std::string message);
  void append(const Diagnostics& other);

  [[nodiscard]] bool has_errors() const;
  [[nodiscard]] std::size_t error_count() const;
  [[nodiscard]] const std::vector<Diagnostic>& items() const { return items_; }
  [[nodiscard]] std::string str() const;  // one diagnostic a line

 private:
  std::vector<Diagnostic> items_;
};

// A failure while running: a stage threw, a library could not be loaded, ...
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The user's input is wrong (file, YAML, parameter, request). Exit status 2.
class InputError : public Error {
 public:
  using Error::Error;
};

// A pipeline failed validation; carries every diagnostic, not just the first.
class ValidationError : public InputError {
 public:
  explicit ValidationError(Diagnostics diagnostics);
  [[nodiscard]] const Diagnostics& diagnostics() const { return diagnostics_; }

 private:
  Diagnostics diagnostics_;
};

// The request is well-formed but cannot be satisfied in this scene: the anchor
// it names is not there, no free space is left, the object is larger than the
// support. `reason` is a short machine-readable code ("anchor_not_found",
// "no_free_space", "object_too_large", ...). Exit status 3.
class InfeasibleError : public Error {
 public:
  InfeasibleError(std::string reason, const std::string& message)
      : Error(message), reason_(std::move(reason)) {}
  [[nodiscard]] const std::string& reason() const { return reason_; }

 private:
  std::string reason_;
};

// The run was cancelled or passed its deadline.
class CancelledError : public Error {
 public:
  using Error::Error;
};

}  // namespace gopla
