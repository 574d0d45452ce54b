#pragma once

// A real HTTP server on 127.0.0.1 for the LLM tests (docs/testing.md: never a mocked libcurl).
// It binds an ephemeral port, answers each request with the next canned response of its
// queue (status, headers, body, delay, a body larger or shorter than announced), and keeps
// every request it received for the test to inspect. cpp-httplib stays inside the .cpp.

#include <chrono>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace nesy::test {

struct CannedResponse {
  int status = 200;
  std::string body;
  std::string content_type = "application/json";
  std::vector<std::pair<std::string, std::string>> headers;
  double delay_seconds = 0;  // before answering; cut short when the server stops
  // Spaces streamed after `body`, so a test can send 50 MB without holding it.
  std::size_t padding_bytes = 0;
  // Content-Length to announce. When it is more than body + padding, the server sends
  // what it has and then drops the connection: a reply truncated in transit.
  std::optional<std::size_t> announced_length;
  bool chunked = false;  // Transfer-Encoding: chunked, no Content-Length
};

struct ReceivedRequest {
  std::string method;
  std::string path;
  std::vector<std::pair<std::string, std::string>> headers;  // names in lower case
  std::vector<std::pair<std::string, std::string>> query;
  std::string body;
  std::chrono::steady_clock::time_point received;

  // The first value of header `name` (any case), or nullopt.
  [[nodiscard]] std::optional<std::string> header(std::string name) const;
  [[nodiscard]] std::optional<std::string> query_value(const std::string& name) const;
};

class HttpTestServer {
 public:
  HttpTestServer();  // listening when constructed
  ~HttpTestServer();
  HttpTestServer(const HttpTestServer&) = delete;
  HttpTestServer& operator=(const HttpTestServer&) = delete;

  [[nodiscard]] int port() const;
  [[nodiscard]] std::string base_url() const;  // http://127.0.0.1:PORT/v1

  void push(CannedResponse response);
  [[nodiscard]] std::vector<ReceivedRequest> requests() const;
  [[nodiscard]] std::size_t request_count() const;
  // Waits until `count` requests have arrived; false after `guard_seconds` (a hang guard).
  [[nodiscard]] bool wait_for_requests(std::size_t count, double guard_seconds = 30) const;

  // Stops serving: pending delays end, the port closes. Called by the destructor.
  void stop();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// A chat-completions reply body as OpenAI sends it.
[[nodiscard]] std::string chat_reply_body(const std::string& text, const std::string& finish_reason = "stop",
                                          int prompt_tokens = 11, int completion_tokens = 7,
                                          const std::string& model = "test-model");
[[nodiscard]] CannedResponse chat_reply(const std::string& text, const std::string& finish_reason = "stop");
// An OpenAI-style error reply: {"error": {"message": ...}}.
[[nodiscard]] CannedResponse error_reply(int status, const std::string& message);

// A 127.0.0.1 port that nothing listens on (bound once by the OS, then released).
[[nodiscard]] int unused_port();

}  // namespace nesy::test
