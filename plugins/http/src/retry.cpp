#include "gopla/http/retry.hpp"

#include <algorithm>
#include <chrono>
#include <thread>

namespace gopla::http {

namespace {

// Sleeps `seconds` in short steps; false when should_stop cut it short.
bool sleep_unless_stopped(double seconds, const std::function<bool()>& should_stop) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point until =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  while (Clock::now() < until) {
    if (should_stop && should_stop()) return false;
    const Clock::duration left = until - Clock::now();
    std::this_thread::sleep_for(std::min<Clock::duration>(left, std::chrono::milliseconds(20)));
  }
  return true;
}

}  // namespace

bool retryable_status(long status) {
  return status == 429 || status == 408 || (status >= 500 && status != 501 && status != 505);
}

Exchange send_with_retries(const Request& request, const RetryPolicy& policy) {
  Exchange exchange;
  double backoff = policy.backoff_s;
  for (int attempt = 0;; ++attempt) {
    Attempt record;
    bool retry = false;
    std::optional<double> retry_after;
    try {
      Response response = send(request);
      record.status = response.status;
      retry = retryable_status(response.status);
      retry_after = response.retry_after_s;
      exchange.response = std::move(response);
      exchange.error.reset();
    } catch (const TransportError& e) {
      record.error = e.what();
      retry = e.kind() == TransportError::Kind::Timeout || e.kind() == TransportError::Kind::Connect;
      exchange.response.reset();
      exchange.error = e;
    }
    if (!retry || attempt >= policy.max_retries) {
      exchange.attempts.push_back(std::move(record));
      return exchange;
    }
    // Retry-After is the server's word; without it, exponential backoff.
    const double wait = retry_after ? std::min(*retry_after, policy.max_retry_after_s)
                                    : std::min(backoff, policy.max_backoff_s);
    backoff *= 2;
    record.waited_s = wait;
    exchange.attempts.push_back(std::move(record));
    if (!sleep_unless_stopped(wait, request.should_stop)) {
      exchange.response.reset();
      exchange.error =
          TransportError(TransportError::Kind::Cancelled, url_for_messages(request.url) + ": cancelled");
      return exchange;
    }
  }
}

}  // namespace gopla::http
