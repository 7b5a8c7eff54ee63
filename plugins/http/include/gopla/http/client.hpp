// A small blocking HTTP client (libcurl) for the plugins that talk to model
// servers: one request, one response, no retries (see retry.hpp for those).
// HTTPS for hosted APIs comes from libcurl's OpenSSL build.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gopla/kernel/error.hpp"

namespace gopla::http {

struct Request {
  std::string method = "POST";
  std::string url;
  // Header lines as (name, value). Values may hold secrets (Authorization):
  // the client never puts a header value into an error message.
  std::vector<std::pair<std::string, std::string>> headers;
  std::string body;
  double timeout_s = 30;  // whole exchange, connection included
  // Polled during the transfer; true aborts it with a Cancelled TransportError.
  std::function<bool()> should_stop;
};

struct Response {
  long status = 0;
  std::string body;
  std::string content_type;
  // Retry-After of a 429 / 503 (delta seconds or an HTTP date), in seconds from now.
  std::optional<double> retry_after_s;
};

// No HTTP response at all: the server could not be reached or did not answer in time.
class TransportError : public Error {
 public:
  enum class Kind { Timeout, Connect, Cancelled, Other };
  TransportError(Kind kind, const std::string& message) : Error(message), kind_(kind) {}
  [[nodiscard]] Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

// Sends `request`; any HTTP status is a Response (the caller judges it). Throws
// TransportError when no response arrived; its message names the URL (without
// user info or query) and the reason, never a header.
[[nodiscard]] Response send(const Request& request);

// scheme://host[:port]/path of `url`: no user:password@, no ?query (keys live there too).
[[nodiscard]] std::string url_for_messages(const std::string& url);

}  // namespace gopla::http
