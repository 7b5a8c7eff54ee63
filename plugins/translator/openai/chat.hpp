// One Chat Completions exchange (POST {base_url}/chat/completions) with the
// retries of gopla/http/retry.hpp, and what its failures mean to a user.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gopla/http/retry.hpp"

namespace gopla::plugins::openai {

struct ChatSettings {
  std::string base_url;  // ".../v1"
  std::string model;
  std::string api_key;      // empty: no Authorization header (local servers)
  std::string api_key_env;  // its variable's name, for messages
  double timeout_s = 60;
  http::RetryPolicy retry;
  double temperature = 0;
  int max_tokens = 512;
};

struct ChatReply {
  std::string content;                  // the assistant message's text
  std::vector<http::Attempt> attempts;  // the HTTP attempts it took
};

// The model gave no usable answer. Messages name the URL and the status and
// quote the server only through http::excerpt: never the key.
class ChatFailure : public Error {
 public:
  ChatFailure(const std::string& message, bool auth, std::vector<http::Attempt> attempts)
      : Error(message), auth_(auth), attempts_(std::move(attempts)) {}
  [[nodiscard]] bool auth() const { return auth_; }  // 401 / 403: a configuration problem
  [[nodiscard]] const std::vector<http::Attempt>& attempts() const { return attempts_; }

 private:
  bool auth_;
  std::vector<http::Attempt> attempts_;
};

// Sends `messages` (and `response_format` when not null). Throws ChatFailure.
[[nodiscard]] ChatReply chat(const ChatSettings& settings, const nlohmann::json& messages,
                             const nlohmann::json& response_format, const std::function<bool()>& should_stop);

// "2 retries (HTTP 429, HTTP 500)" and the like, for notes; empty for none.
[[nodiscard]] std::string describe_retries(const std::vector<http::Attempt>& attempts);

}  // namespace gopla::plugins::openai
