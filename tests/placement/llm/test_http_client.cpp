// The shared HTTP pieces (plugins/http) directly: redaction, URLs in
// messages, base64, the first JSON object of a reply, Retry-After as a date.
#include <ctime>

#include <gtest/gtest.h>

#include "gopla/http/client.hpp"
#include "gopla/http/encoding.hpp"
#include "gopla/http/redact.hpp"
#include "gopla/http/retry.hpp"
#include "loopback_server.hpp"

namespace gopla::test {
namespace {

TEST(HttpRedact, KeyAndBearerTokensAreRemoved) {
  EXPECT_EQ(http::redact("key sk-abc123 and sk-abc123 again", "sk-abc123"), "key *** and *** again");
  EXPECT_EQ(http::redact("Authorization: Bearer xyz-789, more", ""), "Authorization: Bearer ***, more");
  EXPECT_EQ(http::redact("nothing secret", "sk-abc123"), "nothing secret");
  const std::string long_body(1000, 'a');
  const std::string e = http::excerpt("line\none " + long_body, "", 20);
  EXPECT_EQ(e.substr(0, 8), "line one");
  EXPECT_LT(e.size(), 30U);
}

TEST(HttpUrl, MessagesLeaveOutUserInfoAndQuery) {
  EXPECT_EQ(http::url_for_messages("https://user:pw@api.example.com/v1/chat/completions?key=sk-1#x"),
            "https://api.example.com/v1/chat/completions");
  EXPECT_EQ(http::url_for_messages("http://127.0.0.1:8000/detect"), "http://127.0.0.1:8000/detect");
}

TEST(HttpEncoding, Base64RoundTrips) {
  for (const std::string text : {"", "f", "fo", "foo", "foob", "fooba", "foobar"}) {
    const std::string encoded = http::base64_encode(text);
    const auto decoded = http::base64_decode(encoded);
    EXPECT_EQ(std::string(decoded.begin(), decoded.end()), text);
  }
  EXPECT_EQ(http::base64_encode("foobar"), "Zm9vYmFy");
  EXPECT_EQ(http::base64_encode("fooba"), "Zm9vYmE=");
}

TEST(HttpRetry, RetryAfterAsAnHttpDate) {
  LoopbackServer server;
  char date[64];
  const std::time_t when = std::time(nullptr) + 2;
  std::strftime(date, sizeof date, "%a, %d %b %Y %H:%M:%S GMT", std::gmtime(&when));
  server.script("/x", {ScriptedReply{503, "", {{"Retry-After", date}}}, ScriptedReply{200, "ok"}});
  http::Request request;
  request.url = server.url("/x");
  http::RetryPolicy policy;
  policy.max_retries = 1;
  policy.backoff_s = 0.01;
  policy.max_retry_after_s = 0.3;  // the date is 1-2 s ahead: cut to 0.3 s
  const http::Exchange exchange = http::send_with_retries(request, policy);
  ASSERT_TRUE(exchange.ok());
  ASSERT_EQ(exchange.attempts.size(), 2U);
  EXPECT_EQ(exchange.attempts[0].status, 503);
  EXPECT_DOUBLE_EQ(exchange.attempts[0].waited_s, 0.3);
  EXPECT_EQ(exchange.response->body, "ok");
}

TEST(HttpRetry, NotFoundIsFinal) {
  LoopbackServer server;
  server.script("/x", {ScriptedReply{404, "no"}});
  http::Request request;
  request.url = server.url("/x");
  const http::Exchange exchange = http::send_with_retries(request, http::RetryPolicy{});
  EXPECT_FALSE(exchange.ok());
  EXPECT_EQ(exchange.attempts.size(), 1U);
  EXPECT_EQ(exchange.response->status, 404);
}

}  // namespace
}  // namespace gopla::test
