// Helpers shared by the kernel tests: inline YAML, temporary files,
// environment variables and diagnostics assertions.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <gtest/gtest.h>

#include "gopla/kernel/error.hpp"

namespace gopla_test {

// Inline YAML written as R"(\n...)": drops the first newline so that line 1 of
// the YAML is the line after R"(.
[[nodiscard]] std::string yaml(std::string_view text);

// A fresh folder under the system's temporary directory, removed with its contents.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  // Writes `text` to path()/name (folders created as needed) and returns the file's path.
  std::filesystem::path write(const std::string& name, std::string_view text) const;
  // Copies `file` into path()/name and returns the copy's path.
  std::filesystem::path copy(const std::filesystem::path& file, const std::string& name) const;

 private:
  std::filesystem::path path_;
};

// Sets (or, with nullopt, unsets) an environment variable for one scope.
class ScopedEnv {
 public:
  ScopedEnv(std::string name, const std::optional<std::string>& value);
  ~ScopedEnv();
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  std::string name_;
  std::optional<std::string> saved_;
};

// Some error is at `where` ("FILE:LINE:COL") and its message contains `text`.
[[nodiscard]] testing::AssertionResult HasError(const gopla::Diagnostics& diagnostics,
                                                const std::string& where, const std::string& text);

// Like HasError, and it is the only error.
[[nodiscard]] testing::AssertionResult OnlyError(const gopla::Diagnostics& diagnostics,
                                                 const std::string& where, const std::string& text);

// No errors and no warnings.
[[nodiscard]] testing::AssertionResult Clean(const gopla::Diagnostics& diagnostics);

}  // namespace gopla_test
