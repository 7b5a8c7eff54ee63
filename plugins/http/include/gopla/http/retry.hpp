// Retries around http::send: transient failures (429, 5xx, timeouts, refused
// connections) are retried with exponential backoff that honours Retry-After;
// 401 / 403 and other 4xx are final at once.
#pragma once

#include <string>
#include <vector>

#include "gopla/http/client.hpp"

namespace gopla::http {

struct RetryPolicy {
  int max_retries = 2;            // attempts after the first
  double backoff_s = 1.0;         // first wait; doubled after each retry
  double max_backoff_s = 30;      // cap of the doubled wait
  double max_retry_after_s = 60;  // a longer Retry-After is cut to this
};

// One attempt, for the caller's record (notes in results): what came back and how long was waited after.
struct Attempt {
  long status = 0;      // 0: no response
  std::string error;    // transport error, when no response
  double waited_s = 0;  // sleep before the next attempt (0 for the last)
};

// The outcome of the exchange: the last response (success or a final status),
// or, when every attempt failed without a response, the last transport error.
struct Exchange {
  std::optional<Response> response;
  std::optional<TransportError> error;
  std::vector<Attempt> attempts;

  [[nodiscard]] bool ok() const { return response && response->status >= 200 && response->status < 300; }
  [[nodiscard]] int retries() const { return attempts.empty() ? 0 : static_cast<int>(attempts.size()) - 1; }
};

// Whether a status is worth another try (429, 5xx except 501 / 505).
[[nodiscard]] bool retryable_status(long status);

// Sends with retries. Sleeps in short steps, polling request.should_stop
// (cancellation ends the exchange with a Cancelled error). Never throws
// TransportError: it lands in the Exchange.
[[nodiscard]] Exchange send_with_retries(const Request& request, const RetryPolicy& policy);

}  // namespace gopla::http
