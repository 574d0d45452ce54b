#pragma once

// The pieces of a libcurl POST that every HTTP client in core shares (llm/http_backend.cpp,
// perception/http_post.cpp): owning handles, a reply body capped in memory, the transport
// options (TLS verified, no signals, size cap), which curl errors are worth a retry, and the
// URL as it may be shown in a message. Everything here calls libcurl through curl_library():
// load it (and check the result) before using any of it.

#include <curl/curl.h>

#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

namespace nesy::platform {

struct CurlDeleter {
  void operator()(CURL* h) const;
  void operator()(CURLU* u) const;
  void operator()(curl_slist* s) const;
  void operator()(char* s) const;
};
using CurlHandle = std::unique_ptr<CURL, CurlDeleter>;
using CurlUrl = std::unique_ptr<CURLU, CurlDeleter>;
using CurlHeaders = std::unique_ptr<curl_slist, CurlDeleter>;
using CurlString = std::unique_ptr<char, CurlDeleter>;

// The reply body of one attempt, refused (and flagged) as soon as it would exceed `cap`.
struct CappedBody {
  std::string body;
  std::size_t cap = 0;
  bool cap_exceeded = false;
  // Told of each piece as it arrives, after it is kept (a streamed reply is read live).
  std::function<void(std::string_view)> on_data;

  void reset() {
    body.clear();
    cap_exceeded = false;
  }
};

// What a POST sends and where the reply goes. Every pointer must outlive the transfers:
// libcurl copies neither the body nor the error buffer.
struct CurlPost {
  CURLU* url = nullptr;
  curl_slist* headers = nullptr;
  const std::string* body = nullptr;
  std::string user_agent;
  char* error_buffer = nullptr;  // CURL_ERROR_SIZE bytes
  CappedBody* reply = nullptr;   // its cap also refuses an announced oversize reply up front
};

// Sets `post` on `h`: http and https only, TLS peer and host verified, no signals (timeouts
// work on worker threads), any compression this libcurl decodes, the reply into `reply`.
void set_post_options(CURL* h, const CurlPost& post);

// Replaces the body of a POST set up by set_post_options (a request adapted and resent).
void set_post_body(CURL* h, const std::string* body);

// Runs the transfer. With a `cancel` flag, through the multi interface, looking at the
// flag at least every 20 ms: a cancel ends the transfer at once (`cancelled` set,
// CURLE_ABORTED_BY_CALLBACK), also while the server has not yet sent a byte.
[[nodiscard]] CURLcode perform(CURL* h, const std::atomic<bool>* cancel, bool& cancelled);

// Connection failures that may well pass: refused, reset, dropped mid-reply, HTTP/2 errors.
[[nodiscard]] bool is_retryable_curl_error(CURLcode rc);

// scheme://host[:port]/path, without user info or query, which may hold credentials.
[[nodiscard]] std::string shown_url(CURLU* url);

// One attempt's timeouts: the `remaining_seconds` of the caller's deadline for the whole
// transfer (no limit when it has none), and the connect timeout, within that remainder.
void set_attempt_timeouts(CURL* h, bool has_deadline, double remaining_seconds, double connect_timeout_seconds);

// The message for a failed transfer (rc != CURLE_OK, not a timeout or the size cap):
// "reply from URL truncated: …" for a connection dropped mid-reply, else "cannot reach URL: …",
// with libcurl's error buffer or, when it is empty, its description of `rc`.
[[nodiscard]] std::string transfer_failure_message(CURLcode rc, const std::string& shown_url, const char* error_buffer);

}  // namespace nesy::platform
