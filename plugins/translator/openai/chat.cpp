#include "chat.hpp"

#include "gopla/http/redact.hpp"

namespace gopla::plugins::openai {

namespace {

std::string endpoint(const std::string& base_url) {
  std::string url = base_url;
  while (!url.empty() && url.back() == '/') url.pop_back();
  return url + "/chat/completions";
}

std::string attempts_text(std::size_t n) {
  return n == 1 ? "1 attempt" : std::to_string(n) + " attempts";
}

// The message of a JSON error body ({"error": {"message": ...}}), else the body's start.
std::string server_says(const std::string& body, const std::string& key) {
  const nlohmann::json j = nlohmann::json::parse(body, nullptr, false);
  if (!j.is_discarded() && j.is_object()) {
    const auto e = j.find("error");
    if (e != j.end() && e->is_object() && e->contains("message") && (*e)["message"].is_string())
      return http::excerpt((*e)["message"].get<std::string>(), key);
    if (e != j.end() && e->is_string()) return http::excerpt(e->get<std::string>(), key);
  }
  return http::excerpt(body, key);
}

// choices[0].message.content: a string, or (some servers) a list of text parts.
std::optional<std::string> content_of(const nlohmann::json& reply) {
  if (!reply.is_object() || !reply.contains("choices") || !reply["choices"].is_array() ||
      reply["choices"].empty())
    return std::nullopt;
  const nlohmann::json& choice = reply["choices"][0];
  if (!choice.is_object() || !choice.contains("message") || !choice["message"].is_object())
    return std::nullopt;
  const nlohmann::json& content = choice["message"].value("content", nlohmann::json());
  if (content.is_string()) return content.get<std::string>();
  if (content.is_array()) {
    std::string text;
    for (const auto& part : content) {
      if (part.is_object() && part.value("type", "") == "text" && part.contains("text") &&
          part["text"].is_string())
        text += part["text"].get<std::string>();
    }
    return text;
  }
  return std::nullopt;
}

}  // namespace

std::string describe_retries(const std::vector<http::Attempt>& attempts) {
  if (attempts.size() < 2) return {};
  std::string causes;
  for (std::size_t i = 0; i + 1 < attempts.size(); ++i) {
    const auto& a = attempts[i];
    causes += (causes.empty() ? "" : ", ") + (a.status != 0 ? "HTTP " + std::to_string(a.status) : a.error);
  }
  const std::size_t n = attempts.size() - 1;
  return std::to_string(n) + (n == 1 ? " retry (" : " retries (") + causes + ")";
}

ChatReply chat(const ChatSettings& settings, const nlohmann::json& messages,
               const nlohmann::json& response_format, const std::function<bool()>& should_stop) {
  nlohmann::json body = {{"model", settings.model},
                         {"messages", messages},
                         {"temperature", settings.temperature},
                         {"max_tokens", settings.max_tokens},
                         {"stream", false}};
  if (!response_format.is_null()) body["response_format"] = response_format;

  http::Request request;
  request.url = endpoint(settings.base_url);
  request.headers = {{"Content-Type", "application/json"}, {"Accept", "application/json"}};
  if (!settings.api_key.empty()) request.headers.emplace_back("Authorization", "Bearer " + settings.api_key);
  request.body = body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  request.timeout_s = settings.timeout_s;
  request.should_stop = should_stop;

  http::Exchange exchange = http::send_with_retries(request, settings.retry);
  const std::string& key = settings.api_key;
  const std::string where = http::url_for_messages(request.url);
  const std::string tries = attempts_text(exchange.attempts.size());
  if (!exchange.response) {
    const std::string why =
        exchange.error ? http::redact(exchange.error->what(), key) : where + ": no response";
    throw ChatFailure(why + (exchange.attempts.size() > 1 ? " (" + tries + ")" : ""), false,
                      exchange.attempts);
  }
  const http::Response& response = *exchange.response;
  const long status = response.status;
  if (status == 401 || status == 403) {
    const std::string hint =
        settings.api_key.empty()
            ? "no API key was sent: the environment variable " + settings.api_key_env + " is not set"
            : "the server refused the API key from the environment variable " + settings.api_key_env;
    throw ChatFailure("HTTP " + std::to_string(status) + " from " + where + ": " + hint +
                          " (server: " + server_says(response.body, key) + ")",
                      true, exchange.attempts);
  }
  if (status < 200 || status >= 300) {
    std::string what = "HTTP " + std::to_string(status);
    if (status == 429) what += " (rate limited)";
    std::string hint;
    if (status == 400 && !response_format.is_null())
      hint = "; if the server does not support response_format json_schema, set json_schema: false";
    if (status == 404) hint = "; check base_url (it ends in /v1 for most servers) and model";
    throw ChatFailure(
        what + " from " + where + " after " + tries + ": " + server_says(response.body, key) + hint, false,
        exchange.attempts);
  }
  const nlohmann::json reply = nlohmann::json::parse(response.body, nullptr, false);
  const std::optional<std::string> content = reply.is_discarded() ? std::nullopt : content_of(reply);
  if (!content)
    throw ChatFailure(
        where + " answered without choices[0].message.content: " + http::excerpt(response.body, key), false,
        exchange.attempts);
  return {*content, exchange.attempts};
}

}  // namespace gopla::plugins::openai
