#include "support/http_test_server.h"

#include <arpa/inet.h>
#include <httplib.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>

namespace nesy::test {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// Streams `body`, then `padding` spaces, in slices; stops (dropping the connection) when
// the client has gone or when nothing is left although more was announced.
bool write_slice(const std::string& body, std::size_t total, std::size_t offset, std::size_t max_bytes,
                 httplib::DataSink& sink) {
  if (offset >= total) return false;
  const std::size_t n = std::min({max_bytes, total - offset, std::size_t{64} << 10});
  if (offset < body.size()) return sink.write(body.data() + offset, std::min(n, body.size() - offset));
  static const std::string spaces(std::size_t{64} << 10, ' ');
  return sink.write(spaces.data(), n);
}

}  // namespace

struct HttpTestServer::State {
  httplib::Server server;
  std::thread thread;
  int port = 0;
  mutable std::mutex mutex;
  mutable std::condition_variable changed;
  std::deque<CannedResponse> queue;
  std::vector<ReceivedRequest> received;
  bool stopping = false;

  void handle(const httplib::Request& req, httplib::Response& res) {
    ReceivedRequest r;
    r.method = req.method;
    r.path = req.path;
    for (const auto& [name, value] : req.headers) r.headers.emplace_back(lower(name), value);
    for (const auto& [name, value] : req.params) r.query.emplace_back(name, value);
    r.body = req.body;
    r.received = std::chrono::steady_clock::now();

    CannedResponse canned;
    {
      std::unique_lock lock(mutex);
      received.push_back(std::move(r));
      changed.notify_all();
      if (queue.empty()) {
        canned = error_reply(500, "test server: no canned response queued");
      } else {
        canned = std::move(queue.front());
        queue.pop_front();
      }
      if (canned.delay_seconds > 0)
        changed.wait_for(lock, std::chrono::duration<double>(canned.delay_seconds), [this] { return stopping; });
    }

    res.status = canned.status;
    for (const auto& [name, value] : canned.headers) res.set_header(name, value);
    const std::size_t total = canned.body.size() + canned.padding_bytes;
    if (!canned.announced_length && !canned.chunked && canned.padding_bytes == 0) {
      res.set_content(canned.body, canned.content_type);
      return;
    }
    auto body = std::make_shared<const std::string>(std::move(canned.body));
    if (canned.chunked) {
      res.set_chunked_content_provider(canned.content_type, [body, total](std::size_t offset, httplib::DataSink& sink) {
        if (offset >= total) {
          sink.done();
          return true;
        }
        return write_slice(*body, total, offset, total - offset, sink);
      });
    } else {
      res.set_content_provider(canned.announced_length.value_or(total), canned.content_type,
                               [body, total](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
                                 return write_slice(*body, total, offset, length, sink);
                               });
    }
  }
};

std::optional<std::string> ReceivedRequest::header(std::string name) const {
  name = lower(std::move(name));
  for (const auto& [n, v] : headers)
    if (n == name) return v;
  return std::nullopt;
}

std::optional<std::string> ReceivedRequest::query_value(const std::string& name) const {
  for (const auto& [n, v] : query)
    if (n == name) return v;
  return std::nullopt;
}

HttpTestServer::HttpTestServer() : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.server.Post(".*", [&s](const httplib::Request& req, httplib::Response& res) { s.handle(req, res); });
  s.server.set_keep_alive_timeout(1);  // stop() waits for idle keep-alive connections
  s.port = s.server.bind_to_any_port("127.0.0.1");
  if (s.port <= 0) throw std::runtime_error("test server: cannot bind 127.0.0.1");
  // Bound already: connections made before the thread accepts wait in the backlog.
  s.thread = std::thread([&s] { s.server.listen_after_bind(); });
  // Until the loop runs, server.stop() does nothing, and a server stopped that early (a test
  // that never sends a request) would then listen forever and hang its destructor's join.
  for (int i = 0; i < 5000 && !s.server.is_running(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  if (!s.server.is_running()) throw std::runtime_error("test server: the listening thread did not start");
}

HttpTestServer::~HttpTestServer() {
  stop();
}

void HttpTestServer::stop() {
  {
    const std::lock_guard lock(state_->mutex);
    state_->stopping = true;
  }
  state_->changed.notify_all();
  state_->server.stop();
  if (state_->thread.joinable()) state_->thread.join();
}

int HttpTestServer::port() const {
  return state_->port;
}

std::string HttpTestServer::base_url() const {
  return "http://127.0.0.1:" + std::to_string(state_->port) + "/v1";
}

void HttpTestServer::push(CannedResponse response) {
  const std::lock_guard lock(state_->mutex);
  state_->queue.push_back(std::move(response));
}

std::vector<ReceivedRequest> HttpTestServer::requests() const {
  const std::lock_guard lock(state_->mutex);
  return state_->received;
}

std::size_t HttpTestServer::request_count() const {
  const std::lock_guard lock(state_->mutex);
  return state_->received.size();
}

bool HttpTestServer::wait_for_requests(std::size_t count, double guard_seconds) const {
  std::unique_lock lock(state_->mutex);
  return state_->changed.wait_for(lock, std::chrono::duration<double>(guard_seconds),
                                  [&] { return state_->received.size() >= count; });
}

std::string chat_reply_body(const std::string& text, const std::string& finish_reason, int prompt_tokens,
                            int completion_tokens, const std::string& model) {
  const nlohmann::json reply = {
      {"id", "chatcmpl-test"},
      {"object", "chat.completion"},
      {"model", model},
      {"choices",
       {{{"index", 0}, {"message", {{"role", "assistant"}, {"content", text}}}, {"finish_reason", finish_reason}}}},
      {"usage",
       {{"prompt_tokens", prompt_tokens},
        {"completion_tokens", completion_tokens},
        {"total_tokens", prompt_tokens + completion_tokens}}}};
  return reply.dump();
}

CannedResponse chat_reply(const std::string& text, const std::string& finish_reason) {
  CannedResponse r;
  r.body = chat_reply_body(text, finish_reason);
  return r;
}

CannedResponse error_reply(int status, const std::string& message) {
  CannedResponse r;
  r.status = status;
  r.body = nlohmann::json{{"error", {{"message", message}, {"type", "test_error"}}}}.dump();
  return r;
}

int unused_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) throw std::runtime_error("unused_port: socket() failed");
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = 0;
  socklen_t length = sizeof(address);
  sockaddr* generic = reinterpret_cast<sockaddr*>(&address);
  if (::bind(fd, generic, sizeof(address)) != 0 || ::getsockname(fd, generic, &length) != 0) {
    ::close(fd);
    throw std::runtime_error("unused_port: bind() failed");
  }
  const int port = ntohs(address.sin_port);
  ::close(fd);  // never listened on: connecting is refused
  return port;
}

}  // namespace nesy::test
