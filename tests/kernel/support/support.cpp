#include "support.hpp"

#include <cstdlib>
#include <fstream>
#include <random>

namespace gopla_test {

namespace fs = std::filesystem;

std::string yaml(std::string_view text) {
  if (!text.empty() && text.front() == '\n') text.remove_prefix(1);
  return std::string(text);
}

TempDir::TempDir() {
  std::random_device seed;
  std::mt19937_64 random(seed());
  const fs::path base = fs::temp_directory_path();
  for (int attempt = 0; attempt < 100; ++attempt) {
    fs::path candidate = base / ("gopla-test-" + std::to_string(random()));
    if (fs::create_directory(candidate)) {
      path_ = candidate;
      return;
    }
  }
  throw std::runtime_error("cannot create a temporary folder under " + base.string());
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

fs::path TempDir::write(const std::string& name, std::string_view text) const {
  const fs::path file = path_ / name;
  fs::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + file.string());
  return file;
}

fs::path TempDir::copy(const fs::path& file, const std::string& name) const {
  const fs::path target = path_ / name;
  fs::create_directories(target.parent_path());
  fs::copy_file(file, target, fs::copy_options::overwrite_existing);
  return target;
}

ScopedEnv::ScopedEnv(std::string name, const std::optional<std::string>& value) : name_(std::move(name)) {
  if (const char* old = std::getenv(name_.c_str())) saved_ = old;
  if (value) {
    setenv(name_.c_str(), value->c_str(), 1);
  } else {
    unsetenv(name_.c_str());
  }
}

ScopedEnv::~ScopedEnv() {
  if (saved_) {
    setenv(name_.c_str(), saved_->c_str(), 1);
  } else {
    unsetenv(name_.c_str());
  }
}

namespace {

bool matches(const gopla::Diagnostic& d, const std::string& where, const std::string& text) {
  return d.severity == gopla::Severity::Error && d.where.str() == where &&
         d.message.find(text) != std::string::npos;
}

}  // namespace

testing::AssertionResult HasError(const gopla::Diagnostics& diagnostics, const std::string& where,
                                  const std::string& text) {
  for (const auto& d : diagnostics.items()) {
    if (matches(d, where, text)) return testing::AssertionSuccess();
  }
  return testing::AssertionFailure() << "no error at " << where << " containing \"" << text << "\"; got:\n"
                                     << diagnostics.str();
}

testing::AssertionResult OnlyError(const gopla::Diagnostics& diagnostics, const std::string& where,
                                   const std::string& text) {
  auto found = HasError(diagnostics, where, text);
  if (!found) return found;
  if (diagnostics.error_count() != 1) {
    return testing::AssertionFailure() << "expected 1 error, got " << diagnostics.error_count() << ":\n"
                                       << diagnostics.str();
  }
  return testing::AssertionSuccess();
}

testing::AssertionResult Clean(const gopla::Diagnostics& diagnostics) {
  if (diagnostics.items().empty()) return testing::AssertionSuccess();
  return testing::AssertionFailure() << "expected no diagnostics, got:\n" << diagnostics.str();
}

}  // namespace gopla_test
