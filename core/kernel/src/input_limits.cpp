#include "gopla/kernel/input_limits.hpp"

#include <cstdlib>
#include <system_error>

#include "gopla/kernel/error.hpp"

namespace gopla::limits {

std::uint64_t value(const Limit& limit) {
  const char* text = std::getenv(limit.env);
  if (text == nullptr || *text == '\0') return limit.default_value;
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(text, &end, 10);
  if (errno != 0 || end == text || *end != '\0' || v == 0 || *text == '-') {
    throw InputError(std::string(limit.env) + "='" + excerpt(text) +
                     "': expected a positive whole number (the most " + limit.what + ")");
  }
  return v;
}

void check(const Limit& limit, std::uint64_t count, const std::string& where) {
  const std::uint64_t most = value(limit);
  if (count > most) {
    throw InputError(where + ": " + std::to_string(count) + " is more than the " + std::to_string(most) +
                     " " + limit.what + " (set " + limit.env + " to raise it)");
  }
}

void check_file_size(const Limit& limit, const std::filesystem::path& file) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) return;
  const std::uint64_t most = value(limit);
  if (size > most) {
    throw InputError(file.string() + ": the file has " + std::to_string(size) + " bytes, more than the " +
                     std::to_string(most) + " " + limit.what + " (set " + limit.env + " to raise it)");
  }
}

std::string excerpt(std::string_view text, std::size_t max_chars) {
  static const char* hex = "0123456789abcdef";
  std::string out;
  std::size_t shown = 0;
  for (const char ch : text) {
    if (shown == max_chars) {
      out += "...";
      break;
    }
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c != 0x7f) {  // UTF-8 passes; JSON output repairs bad bytes
      out += ch;
    } else {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
    ++shown;
  }
  return out;
}

}  // namespace gopla::limits
