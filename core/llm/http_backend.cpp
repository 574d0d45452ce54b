#include "llm/http_backend.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <memory>
#include <optional>
#include <random>
#include <thread>

#include "about/build_info.h"
#include "llm/curl_library.h"
#include "llm/http_retry.h"
#include "llm/openai_wire.h"

namespace nesy::llm {
namespace {

using Clock = std::chrono::steady_clock;

// libcurl's functions; complete() has made sure the library is loaded before any use.
const CurlLibrary& curl_api() {
  return *curl_library();
}

struct CurlDeleter {
  void operator()(CURL* h) const { curl_api().easy_cleanup(h); }
  void operator()(CURLU* u) const { curl_api().url_cleanup(u); }
  void operator()(curl_slist* s) const { curl_api().slist_free_all(s); }
  void operator()(char* s) const { curl_api().free(s); }
};
using CurlHandle = std::unique_ptr<CURL, CurlDeleter>;
using CurlUrl = std::unique_ptr<CURLU, CurlDeleter>;
using CurlHeaders = std::unique_ptr<curl_slist, CurlDeleter>;
using CurlString = std::unique_ptr<char, CurlDeleter>;

// What one attempt's callbacks learn, beyond the CURLcode.
struct Transfer {
  std::string body;
  std::size_t cap = 0;
  const std::atomic<bool>* cancel = nullptr;
  bool cap_exceeded = false;
  bool cancelled = false;
};

std::size_t on_body(char* data, std::size_t size, std::size_t count, void* user) {
  auto* t = static_cast<Transfer*>(user);
  const std::size_t bytes = size * count;
  // Refused before appending, so memory never holds more than the cap.
  if (bytes > t->cap - t->body.size()) {
    t->cap_exceeded = true;
    return CURL_WRITEFUNC_ERROR;
  }
  t->body.append(data, bytes);
  return bytes;
}

// libcurl calls this often while data flows and about once a second while it waits.
int on_progress(void* user, curl_off_t, curl_off_t, curl_off_t, curl_off_t) {
  auto* t = static_cast<Transfer*>(user);
  if (t->cancel != nullptr && t->cancel->load()) t->cancelled = true;
  return t->cancelled ? 1 : 0;
}

bool is_retryable_curl_error(CURLcode rc) {
  switch (rc) {
    case CURLE_COULDNT_CONNECT:
    case CURLE_SEND_ERROR:
    case CURLE_RECV_ERROR:
    case CURLE_GOT_NOTHING:
    case CURLE_PARTIAL_FILE:  // the connection dropped mid-reply
    case CURLE_HTTP2:
    case CURLE_HTTP2_STREAM:
      return true;
    default:
      return false;
  }
}

// The endpoint as curl parses it, and as it may be shown: scheme, host, port and path,
// without user info or query, which may hold credentials.
struct Endpoint {
  CurlUrl url;
  std::string shown;
  std::string error;
};

Endpoint make_endpoint(const HttpSettings& s) {
  Endpoint e;
  e.url.reset(curl_api().url());
  std::string base = s.base_url;
  while (!base.empty() && base.back() == '/') base.pop_back();
  const std::string full = base + "/chat/completions";
  if (const CURLUcode rc = curl_api().url_set(e.url.get(), CURLUPART_URL, full.c_str(), 0); rc != CURLUE_OK) {
    e.error = fmt::format("invalid base URL: {}", curl_api().url_strerror(rc));
    return e;
  }
  for (const auto& [key, value] : s.query) {
    const std::string pair = key + "=" + value;
    if (const CURLUcode rc =
            curl_api().url_set(e.url.get(), CURLUPART_QUERY, pair.c_str(), CURLU_APPENDQUERY | CURLU_URLENCODE);
        rc != CURLUE_OK) {
      e.error = fmt::format("invalid query parameter '{}': {}", key, curl_api().url_strerror(rc));
      return e;
    }
  }
  const auto part = [&](CURLUPart which) {
    char* text = nullptr;
    if (curl_api().url_get(e.url.get(), which, &text, 0) != CURLUE_OK) return std::string();
    const CurlString owned(text);
    return std::string(text);
  };
  const std::string port = part(CURLUPART_PORT);
  e.shown =
      part(CURLUPART_SCHEME) + "://" + part(CURLUPART_HOST) + (port.empty() ? "" : ":" + port) + part(CURLUPART_PATH);
  return e;
}

// Request headers. The key goes straight from the environment into the list that curl
// sends; nothing else sees it.
CurlHeaders make_headers(const HttpSettings& s, bool& key_missing) {
  curl_slist* list = nullptr;
  const auto add = [&list](const std::string& line) { list = curl_api().slist_append(list, line.c_str()); };
  add("Content-Type: application/json");
  add("Accept: application/json");
  add("Expect:");  // no 100-continue round trip before the body
  key_missing = false;
  if (!s.api_key_env.empty()) {
    const char* key = std::getenv(s.api_key_env.c_str());
    if (key != nullptr && *key != '\0') {
      const bool bearer = s.api_key_header == "Authorization" || s.api_key_header.empty();
      add(bearer ? std::string("Authorization: Bearer ") + key : s.api_key_header + ": " + key);
    } else {
      key_missing = true;
    }
  }
  for (const auto& [name, value] : s.extra_headers) add(name + ": " + value);
  return CurlHeaders(list);
}

double seconds_between(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

long to_millis(double seconds) {
  return std::max(1L, static_cast<long>(seconds * 1000.0));
}

// Waits `seconds` in short slices, so a cancellation ends the wait at once.
bool sleep_unless_cancelled(double seconds, const std::atomic<bool>* cancel) {
  const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  while (Clock::now() < until) {
    if (cancel != nullptr && cancel->load()) return false;
    std::this_thread::sleep_for(std::min<Clock::duration>(std::chrono::milliseconds(20), until - Clock::now()));
  }
  return cancel == nullptr || !cancel->load();
}

Result failure(const char* code, std::string message, long http_status, int attempts) {
  Result r;
  r.error = Error{code, std::move(message), static_cast<int>(http_status), attempts};
  return r;
}

double unit_random() {
  thread_local std::minstd_rand engine{std::random_device{}()};
  return std::uniform_real_distribution<double>(0.0, 1.0)(engine);
}

}  // namespace

HttpBackend::HttpBackend(HttpSettings settings) : settings_(std::move(settings)) {}

Result HttpBackend::complete(const Request& request) {
  const auto start = Clock::now();
  const bool has_deadline = request.timeout_seconds > 0;
  const auto deadline =
      has_deadline
          ? start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(request.timeout_seconds))
          : Clock::time_point::max();
  const auto is_cancelled = [&] { return request.cancel != nullptr && request.cancel->load(); };

  std::string load_error;
  if (curl_library(&load_error) == nullptr) {
    return failure(kTransportError, "the HTTP backend needs libcurl: " + load_error, 0, 0);
  }
  const Endpoint endpoint = make_endpoint(settings_);
  if (!endpoint.error.empty()) return failure(kTransportError, endpoint.error, 0, 0);
  const CurlHandle curl(curl_api().easy_init());
  if (!curl) return failure(kTransportError, "cannot initialise libcurl", 0, 0);
  bool key_missing = false;
  const CurlHeaders headers = make_headers(settings_, key_missing);
  const std::string body = wire::chat_request_body(request, settings_.model);
  const std::string user_agent = "nesyplan/" + about::version();

  Transfer transfer;
  transfer.cap = settings_.max_response_bytes;
  transfer.cancel = request.cancel;
  char curl_message[CURL_ERROR_SIZE] = {};

  CURL* h = curl.get();
  curl_api().easy_setopt(h, CURLOPT_CURLU, endpoint.url.get());
  curl_api().easy_setopt(h, CURLOPT_PROTOCOLS_STR, "http,https");
  curl_api().easy_setopt(h, CURLOPT_HTTPHEADER, headers.get());
  curl_api().easy_setopt(h, CURLOPT_POST, 1L);
  curl_api().easy_setopt(h, CURLOPT_POSTFIELDS, body.data());
  curl_api().easy_setopt(h, CURLOPT_POSTFIELDSIZE_LARGE, static_cast<curl_off_t>(body.size()));
  curl_api().easy_setopt(h, CURLOPT_USERAGENT, user_agent.c_str());
  curl_api().easy_setopt(h, CURLOPT_ACCEPT_ENCODING, "");  // whatever this libcurl can decompress
  curl_api().easy_setopt(h, CURLOPT_NOSIGNAL, 1L);         // timeouts without SIGALRM: we run on worker threads
  curl_api().easy_setopt(h, CURLOPT_SSL_VERIFYPEER, 1L);
  curl_api().easy_setopt(h, CURLOPT_SSL_VERIFYHOST, 2L);
  curl_api().easy_setopt(h, CURLOPT_ERRORBUFFER, curl_message);
  curl_api().easy_setopt(h, CURLOPT_WRITEFUNCTION, on_body);
  curl_api().easy_setopt(h, CURLOPT_WRITEDATA, &transfer);
  curl_api().easy_setopt(h, CURLOPT_NOPROGRESS, 0L);
  curl_api().easy_setopt(h, CURLOPT_XFERINFOFUNCTION, on_progress);
  curl_api().easy_setopt(h, CURLOPT_XFERINFODATA, &transfer);
  // Refuses an announced oversize reply before its body arrives; on_body catches the rest.
  curl_api().easy_setopt(h, CURLOPT_MAXFILESIZE_LARGE, static_cast<curl_off_t>(settings_.max_response_bytes));

  const std::string& url = endpoint.shown;
  const auto cancelled = [&](int attempts) { return failure(kCancelled, "request cancelled", 0, attempts); };
  const auto timed_out = [&](int attempts) {
    return failure(kTransportError, fmt::format("no reply from {} within {:g} s", url, request.timeout_seconds), 0,
                   attempts);
  };

  for (int attempt = 1;; ++attempt) {
    if (is_cancelled()) return cancelled(attempt - 1);
    const double remaining = has_deadline ? seconds_between(Clock::now(), deadline) : 0;
    if (has_deadline && remaining <= 0) return timed_out(attempt - 1);
    curl_api().easy_setopt(h, CURLOPT_TIMEOUT_MS, has_deadline ? to_millis(remaining) : 0L);
    curl_api().easy_setopt(h, CURLOPT_CONNECTTIMEOUT_MS,
                           to_millis(has_deadline ? std::min(remaining, settings_.connect_timeout_seconds)
                                                  : settings_.connect_timeout_seconds));
    transfer.body.clear();
    transfer.cap_exceeded = false;
    curl_message[0] = '\0';

    const CURLcode rc = curl_api().easy_perform(h);
    long status = 0;
    curl_api().easy_getinfo(h, CURLINFO_RESPONSE_CODE, &status);

    Result outcome;
    bool retry = false;
    std::optional<double> retry_after;
    if (transfer.cancelled) return cancelled(attempt);
    if (transfer.cap_exceeded || rc == CURLE_FILESIZE_EXCEEDED) {
      return failure(kTransportError,
                     fmt::format("response from {} exceeded {} bytes", url, settings_.max_response_bytes), status,
                     attempt);
    }
    if (rc == CURLE_OPERATION_TIMEDOUT && (!has_deadline || Clock::now() + std::chrono::milliseconds(5) < deadline)) {
      // The connect timeout, not the request's: the server may come back.
      outcome = failure(kTransportError, fmt::format("cannot reach {}: {}", url, curl_message), 0, attempt);
      retry = true;
    } else if (rc == CURLE_OPERATION_TIMEDOUT) {
      return timed_out(attempt);
    } else if (rc != CURLE_OK) {
      const std::string detail = curl_message[0] != '\0' ? curl_message : curl_api().easy_strerror(rc);
      outcome = failure(kTransportError,
                        rc == CURLE_PARTIAL_FILE ? fmt::format("reply from {} truncated: {}", url, detail)
                                                 : fmt::format("cannot reach {}: {}", url, detail),
                        status, attempt);
      retry = is_retryable_curl_error(rc);
    } else if (status >= 200 && status < 300) {
      Result parsed = wire::parse_chat_reply(transfer.body);
      if (!parsed.ok()) {
        parsed.error.message = fmt::format("{} (from {})", parsed.error.message, url);
        parsed.error.http_status = static_cast<int>(status);
        parsed.error.attempts = attempt;
        return parsed;
      }
      Response& response = *parsed.response;
      if (response.model.empty()) response.model = settings_.model;
      response.backend = name();
      response.simulated = false;
      response.latency_seconds = seconds_between(start, Clock::now());
      return parsed;
    } else {
      const std::string server = wire::server_error_message(transfer.body);
      std::string message = fmt::format("HTTP {} from {}", status, url);
      if (!server.empty()) message += ": " + server;
      if ((status == 401 || status == 403) && key_missing)
        message += fmt::format(" (environment variable {} is not set)", settings_.api_key_env);
      outcome = failure(kTransportError, std::move(message), status, attempt);
      retry = is_retryable_status(status);
      curl_off_t after = 0;
      if (curl_api().easy_getinfo(h, CURLINFO_RETRY_AFTER, &after) == CURLE_OK && after > 0)
        retry_after = static_cast<double>(after);
    }

    if (!retry) return outcome;
    if (attempt > settings_.max_retries) {
      outcome.error.message += fmt::format(" ({} attempts)", attempt);
      return outcome;
    }
    const double wait = retry_delay_seconds(settings_, attempt, unit_random(), retry_after);
    if (has_deadline && Clock::now() + std::chrono::duration<double>(wait) >= deadline) {
      outcome.error.message += fmt::format(" ({} attempts; no time left in the {:g} s timeout for another)", attempt,
                                           request.timeout_seconds);
      return outcome;
    }
    if (!sleep_unless_cancelled(wait, request.cancel)) return cancelled(attempt);
  }
}

}  // namespace nesy::llm
