// Keeping secrets out of text that leaves a plugin: error messages, notes,
// results. Server replies are quoted only through these.
#pragma once

#include <string>
#include <string_view>

namespace gopla::http {

// `text` with every occurrence of `secret` (when non-empty) and every
// "Bearer <token>" replaced by "***".
[[nodiscard]] std::string redact(std::string text, std::string_view secret);

// The start of a server's reply for an error message: redacted, control
// characters flattened, at most `max_chars` characters (then "…").
[[nodiscard]] std::string excerpt(const std::string& body, std::string_view secret,
                                  std::size_t max_chars = 300);

}  // namespace gopla::http
