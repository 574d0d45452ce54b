#include "llm/http_backend.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <optional>
#include <thread>

#include "about/build_info.h"
#include "llm/openai_wire.h"
#include "platform/curl_library.h"
#include "platform/curl_transfer.h"
#include "platform/http_error_body.h"
#include "platform/http_retry.h"

namespace nesy::llm {
namespace {

using Clock = std::chrono::steady_clock;

// libcurl's functions; complete() has made sure the library is loaded before any use.
const platform::CurlLibrary& curl_api() {
  return *platform::curl_library();
}

// What the progress callback learns, beyond the CURLcode.
struct Cancellation {
  const std::atomic<bool>* cancel = nullptr;
  bool cancelled = false;
};

// libcurl calls this often while data flows and about once a second while it waits.
int on_progress(void* user, curl_off_t, curl_off_t, curl_off_t, curl_off_t) {
  auto* c = static_cast<Cancellation*>(user);
  if (c->cancel != nullptr && c->cancel->load()) c->cancelled = true;
  return c->cancelled ? 1 : 0;
}

// The endpoint as curl parses it, and as it may be shown: scheme, host, port and path,
// without user info or query, which may hold credentials.
struct Endpoint {
  platform::CurlUrl url;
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
  e.shown = platform::shown_url(e.url.get());
  return e;
}

// Request headers. The key goes straight from the environment into the list that curl
// sends; nothing else sees it.
platform::CurlHeaders make_headers(const HttpSettings& s, bool& key_missing) {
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
  return platform::CurlHeaders(list);
}

double seconds_between(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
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

platform::RetryBackoff backoff(const HttpSettings& s) {
  return {s.backoff_base_seconds, s.backoff_cap_seconds, s.retry_after_cap_seconds};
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
  if (platform::curl_library(&load_error) == nullptr) {
    return failure(kTransportError, "the HTTP backend needs libcurl: " + load_error, 0, 0);
  }
  const Endpoint endpoint = make_endpoint(settings_);
  if (!endpoint.error.empty()) return failure(kTransportError, endpoint.error, 0, 0);
  const platform::CurlHandle curl(curl_api().easy_init());
  if (!curl) return failure(kTransportError, "cannot initialise libcurl", 0, 0);
  bool key_missing = false;
  const platform::CurlHeaders headers = make_headers(settings_, key_missing);
  const std::string body = wire::chat_request_body(request, settings_.model);
  const std::string user_agent = "nesyplan/" + about::version();

  platform::CappedBody reply;
  reply.cap = settings_.max_response_bytes;
  Cancellation cancellation;
  cancellation.cancel = request.cancel;
  char curl_message[CURL_ERROR_SIZE] = {};

  CURL* h = curl.get();
  platform::set_post_options(h, {endpoint.url.get(), headers.get(), &body, user_agent, curl_message, &reply});
  curl_api().easy_setopt(h, CURLOPT_NOPROGRESS, 0L);
  curl_api().easy_setopt(h, CURLOPT_XFERINFOFUNCTION, on_progress);
  curl_api().easy_setopt(h, CURLOPT_XFERINFODATA, &cancellation);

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
    platform::set_attempt_timeouts(h, has_deadline, remaining, settings_.connect_timeout_seconds);
    reply.reset();
    curl_message[0] = '\0';

    const CURLcode rc = curl_api().easy_perform(h);
    long status = 0;
    curl_api().easy_getinfo(h, CURLINFO_RESPONSE_CODE, &status);

    Result outcome;
    bool retry = false;
    std::optional<double> retry_after;
    if (cancellation.cancelled) return cancelled(attempt);
    if (reply.cap_exceeded || rc == CURLE_FILESIZE_EXCEEDED) {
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
      outcome = failure(kTransportError, platform::transfer_failure_message(rc, url, curl_message), status, attempt);
      retry = platform::is_retryable_curl_error(rc);
    } else if (status >= 200 && status < 300) {
      Result parsed = wire::parse_chat_reply(reply.body);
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
      const std::string server = platform::server_error_message(reply.body);
      std::string message = fmt::format("HTTP {} from {}", status, url);
      if (!server.empty()) message += ": " + server;
      if ((status == 401 || status == 403) && key_missing)
        message += fmt::format(" (environment variable {} is not set)", settings_.api_key_env);
      outcome = failure(kTransportError, std::move(message), status, attempt);
      retry = platform::is_retryable_status(status);
      curl_off_t after = 0;
      if (curl_api().easy_getinfo(h, CURLINFO_RETRY_AFTER, &after) == CURLE_OK && after > 0)
        retry_after = static_cast<double>(after);
    }

    if (!retry) return outcome;
    if (attempt > settings_.max_retries) {
      outcome.error.message += fmt::format(" ({} attempts)", attempt);
      return outcome;
    }
    const double wait =
        platform::retry_delay_seconds(backoff(settings_), attempt, platform::retry_jitter(), retry_after);
    if (has_deadline && Clock::now() + std::chrono::duration<double>(wait) >= deadline) {
      outcome.error.message += fmt::format(" ({} attempts; no time left in the {:g} s timeout for another)", attempt,
                                           request.timeout_seconds);
      return outcome;
    }
    if (!sleep_unless_cancelled(wait, request.cancel)) return cancelled(attempt);
  }
}

}  // namespace nesy::llm
