#include "gopla/http/redact.hpp"

#include <cctype>
#include <regex>

namespace gopla::http {

std::string redact(std::string text, std::string_view secret) {
  if (!secret.empty()) {
    for (auto at = text.find(secret); at != std::string::npos; at = text.find(secret, at + 3))
      text.replace(at, secret.size(), "***");
  }
  // Whatever token a server echoes back (its own key, a proxy's): a bearer token is never quoted.
  static const std::regex bearer(R"((Bearer|bearer|BEARER)\s+[^\s"',;]+)");
  return std::regex_replace(text, bearer, "$1 ***");
}

std::string excerpt(const std::string& body, std::string_view secret, std::size_t max_chars) {
  std::string text = redact(body, secret);
  for (char& c : text) {
    if (std::iscntrl(static_cast<unsigned char>(c))) c = ' ';
  }
  if (text.size() > max_chars) {
    // Do not cut a UTF-8 sequence in half.
    std::size_t cut = max_chars;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
    text = text.substr(0, cut) + "…";
  }
  return text;
}

}  // namespace gopla::http
