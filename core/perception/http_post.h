#pragma once

// One POST with the LLM backend's transport policy (llm/http_backend.h), for perception's
// HTTP detector: libcurl loaded at run time (platform/curl_library.h), retries with jittered
// back-off on 429/5xx and dropped connections (platform/http_retry.h), one deadline over all
// attempts, a cap on the reply's size, TLS verified (platform/curl_transfer.h). The chat
// backend keeps its own retry loop because its errors are values (llm::Result) and it can be
// cancelled; here every failure is a std::runtime_error, which is what Detector::detect promises.

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace nesy::perception {

struct HttpPostOptions {
  std::string url;                                           // shown in errors without user info or query
  std::vector<std::pair<std::string, std::string>> headers;  // sent as they are; may hold a key
  std::string content_type = "application/json";
  double timeout_seconds = 30;  // all attempts and waits together; 0 = none
  double connect_timeout_seconds = 10;
  std::size_t max_response_bytes = std::size_t{64} << 20;
  int max_retries = 2;
  double backoff_base_seconds = 0.5;
  double backoff_cap_seconds = 8;
  double retry_after_cap_seconds = 30;
};

struct HttpPostReply {
  long status = 0;   // 2xx, or a status not worth retrying (or the last of the retries)
  std::string body;  // at most max_response_bytes
  int attempts = 0;
  std::string shown_url;  // scheme://host:port/path, safe to put in a message
};

// The reply to the last attempt. Throws std::runtime_error, naming the URL, when libcurl
// cannot be loaded, the URL is invalid, the server cannot be reached (after the retries),
// the deadline passes, or the reply exceeds the cap.
[[nodiscard]] HttpPostReply http_post(const HttpPostOptions& options, const std::string& body);

}  // namespace nesy::perception
