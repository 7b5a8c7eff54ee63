// A scripted HTTP server on 127.0.0.1 (cpp-httplib) for the HTTP plugins'
// tests: every POST to a path gets the next scripted reply for it (the last
// one repeats), and every request is recorded with its arrival time.
#pragma once

#include <atomic>
#include <chrono>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <httplib.h>

namespace gopla::test {

struct ScriptedReply {
  // Not explicit: the tests write replies as brace lists. NOLINTNEXTLINE(google-explicit-constructor)
  ScriptedReply(int status = 200, std::string body = {}, std::map<std::string, std::string> headers = {},
                double delay_s = 0)
      : status(status), body(std::move(body)), headers(std::move(headers)), delay_s(delay_s) {}

  int status;
  std::string body;
  std::map<std::string, std::string> headers;  // e.g. Retry-After
  double delay_s;                              // wait before answering (timeouts)
  // The body is the request's Authorization header (a server echoing the key back).
  bool echo_authorization = false;
};

struct RecordedRequest {
  std::string path;
  std::string body;
  std::string authorization;
  std::chrono::steady_clock::time_point at;
};

class LoopbackServer {
 public:
  LoopbackServer() {
    server_.Post(R"(/.*)", [this](const httplib::Request& req, httplib::Response& res) { answer(req, res); });
    port_ = server_.bind_to_any_port("127.0.0.1");
    thread_ = std::thread([this] { server_.listen_after_bind(); });
    while (!server_.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ~LoopbackServer() {
    stopping_ = true;
    server_.stop();
    thread_.join();
  }
  LoopbackServer(const LoopbackServer&) = delete;
  LoopbackServer& operator=(const LoopbackServer&) = delete;

  [[nodiscard]] int port() const { return port_; }
  [[nodiscard]] std::string url(const std::string& path = "") const {
    return "http://127.0.0.1:" + std::to_string(port_) + path;
  }

  // Replies for `path`, in order; the last one repeats.
  void script(const std::string& path, std::vector<ScriptedReply> replies) {
    std::lock_guard lock(mutex_);
    scripts_[path] = std::deque<ScriptedReply>(replies.begin(), replies.end());
  }

  [[nodiscard]] std::vector<RecordedRequest> requests() const {
    std::lock_guard lock(mutex_);
    return requests_;
  }

 private:
  void answer(const httplib::Request& req, httplib::Response& res) {
    ScriptedReply reply(404, R"({"error": {"message": "no script for this path"}})");
    {
      std::lock_guard lock(mutex_);
      requests_.push_back(
          {req.path, req.body, req.get_header_value("Authorization"), std::chrono::steady_clock::now()});
      auto it = scripts_.find(req.path);
      if (it != scripts_.end() && !it->second.empty()) {
        reply = it->second.front();
        if (it->second.size() > 1) it->second.pop_front();
      }
    }
    // Interruptible, so that the destructor does not wait out a long delay.
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(reply.delay_s);
    while (!stopping_ && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    res.status = reply.status;
    for (const auto& [name, value] : reply.headers) res.set_header(name, value);
    const std::string body = reply.echo_authorization
                                 ? R"({"error": {"message": "Incorrect API key provided: )" +
                                       req.get_header_value("Authorization") + R"("}})"
                                 : reply.body;
    res.set_content(body, "application/json");
  }

  httplib::Server server_;
  int port_ = 0;
  std::thread thread_;
  std::atomic<bool> stopping_{false};
  mutable std::mutex mutex_;
  std::map<std::string, std::deque<ScriptedReply>> scripts_;
  std::vector<RecordedRequest> requests_;
};

// A loopback port where nothing listens: bound to get a free one, then closed.
inline int closed_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = 0;
  ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address);
  socklen_t size = sizeof address;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &size);
  ::close(fd);
  return ntohs(address.sin_port);
}

}  // namespace gopla::test
