#include "perception/http_post.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <optional>
#include <random>
#include <stdexcept>
#include <thread>

#include "about/build_info.h"
#include "llm/curl_library.h"
#include "llm/http_retry.h"

namespace nesy::perception {
namespace {

using Clock = std::chrono::steady_clock;

const llm::CurlLibrary& curl_api() {
  return *llm::curl_library();  // http_post checks it loaded before any use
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

struct Transfer {
  std::string body;
  std::size_t cap = 0;
  bool cap_exceeded = false;
};

std::size_t on_body(char* data, std::size_t size, std::size_t count, void* user) {
  auto* t = static_cast<Transfer*>(user);
  const std::size_t bytes = size * count;
  if (bytes > t->cap - t->body.size()) {  // refused before appending: memory stays under the cap
    t->cap_exceeded = true;
    return CURL_WRITEFUNC_ERROR;
  }
  t->body.append(data, bytes);
  return bytes;
}

bool is_retryable_curl_error(CURLcode rc) {
  switch (rc) {
    case CURLE_COULDNT_CONNECT:
    case CURLE_SEND_ERROR:
    case CURLE_RECV_ERROR:
    case CURLE_GOT_NOTHING:
    case CURLE_PARTIAL_FILE:
    case CURLE_HTTP2:
    case CURLE_HTTP2_STREAM:
      return true;
    default:
      return false;
  }
}

// The URL without user info or query, which may hold credentials.
std::string shown_url(CURLU* url) {
  const auto part = [&](CURLUPart which) {
    char* text = nullptr;
    if (curl_api().url_get(url, which, &text, 0) != CURLUE_OK) return std::string();
    const CurlString owned(text);
    return std::string(text);
  };
  const std::string port = part(CURLUPART_PORT);
  return part(CURLUPART_SCHEME) + "://" + part(CURLUPART_HOST) + (port.empty() ? "" : ":" + port) +
         part(CURLUPART_PATH);
}

long to_millis(double seconds) {
  return std::max(1L, static_cast<long>(seconds * 1000.0));
}

double unit_random() {
  thread_local std::minstd_rand engine{std::random_device{}()};
  return std::uniform_real_distribution<double>(0.0, 1.0)(engine);
}

// The retry policy is the LLM backend's; it reads its knobs from llm::HttpSettings.
double retry_delay(const HttpPostOptions& o, int retry, std::optional<double> retry_after) {
  llm::HttpSettings s;
  s.backoff_base_seconds = o.backoff_base_seconds;
  s.backoff_cap_seconds = o.backoff_cap_seconds;
  s.retry_after_cap_seconds = o.retry_after_cap_seconds;
  return llm::retry_delay_seconds(s, retry, unit_random(), retry_after);
}

}  // namespace

HttpPostReply http_post(const HttpPostOptions& o, const std::string& body) {
  const auto start = Clock::now();
  const bool has_deadline = o.timeout_seconds > 0;
  const auto deadline =
      has_deadline
          ? start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.timeout_seconds))
          : Clock::time_point::max();

  std::string load_error;
  if (llm::curl_library(&load_error) == nullptr)
    throw std::runtime_error("the HTTP detector needs libcurl: " + load_error);
  const CurlUrl url(curl_api().url());
  if (const CURLUcode rc = curl_api().url_set(url.get(), CURLUPART_URL, o.url.c_str(), 0); rc != CURLUE_OK)
    throw std::runtime_error(fmt::format("invalid detector URL: {}", curl_api().url_strerror(rc)));
  HttpPostReply reply;
  reply.shown_url = shown_url(url.get());
  const std::string& shown = reply.shown_url;

  curl_slist* list = nullptr;
  const auto add = [&list](const std::string& line) { list = curl_api().slist_append(list, line.c_str()); };
  add("Content-Type: " + o.content_type);
  add("Accept: application/json");
  add("Expect:");  // no 100-continue round trip before a multi-megabyte image
  for (const auto& [name, value] : o.headers) add(name + ": " + value);
  const CurlHeaders headers(list);

  const CurlHandle curl(curl_api().easy_init());
  if (!curl) throw std::runtime_error("cannot initialise libcurl");
  const std::string user_agent = "nesyplan/" + about::version();
  Transfer transfer;
  transfer.cap = o.max_response_bytes;
  char curl_message[CURL_ERROR_SIZE] = {};

  CURL* h = curl.get();
  const auto& api = curl_api();
  api.easy_setopt(h, CURLOPT_CURLU, url.get());
  api.easy_setopt(h, CURLOPT_PROTOCOLS_STR, "http,https");
  api.easy_setopt(h, CURLOPT_HTTPHEADER, headers.get());
  api.easy_setopt(h, CURLOPT_POST, 1L);
  api.easy_setopt(h, CURLOPT_POSTFIELDS, body.data());
  api.easy_setopt(h, CURLOPT_POSTFIELDSIZE_LARGE, static_cast<curl_off_t>(body.size()));
  api.easy_setopt(h, CURLOPT_USERAGENT, user_agent.c_str());
  api.easy_setopt(h, CURLOPT_ACCEPT_ENCODING, "");
  api.easy_setopt(h, CURLOPT_NOSIGNAL, 1L);  // timeouts without SIGALRM: detectors run on worker threads
  api.easy_setopt(h, CURLOPT_SSL_VERIFYPEER, 1L);
  api.easy_setopt(h, CURLOPT_SSL_VERIFYHOST, 2L);
  api.easy_setopt(h, CURLOPT_ERRORBUFFER, curl_message);
  api.easy_setopt(h, CURLOPT_WRITEFUNCTION, on_body);
  api.easy_setopt(h, CURLOPT_WRITEDATA, &transfer);
  api.easy_setopt(h, CURLOPT_MAXFILESIZE_LARGE, static_cast<curl_off_t>(o.max_response_bytes));

  const auto timed_out = [&] {
    return std::runtime_error(fmt::format("no reply from {} within {:g} s", shown, o.timeout_seconds));
  };
  for (int attempt = 1;; ++attempt) {
    const double remaining = has_deadline ? std::chrono::duration<double>(deadline - Clock::now()).count() : 0;
    if (has_deadline && remaining <= 0) throw timed_out();
    api.easy_setopt(h, CURLOPT_TIMEOUT_MS, has_deadline ? to_millis(remaining) : 0L);
    api.easy_setopt(
        h, CURLOPT_CONNECTTIMEOUT_MS,
        to_millis(has_deadline ? std::min(remaining, o.connect_timeout_seconds) : o.connect_timeout_seconds));
    transfer.body.clear();
    transfer.cap_exceeded = false;
    curl_message[0] = '\0';

    const CURLcode rc = api.easy_perform(h);
    long status = 0;
    api.easy_getinfo(h, CURLINFO_RESPONSE_CODE, &status);
    reply.attempts = attempt;

    std::string failure;
    bool retry = false;
    std::optional<double> retry_after;
    if (transfer.cap_exceeded || rc == CURLE_FILESIZE_EXCEEDED) {
      throw std::runtime_error(fmt::format("response from {} exceeded {} bytes", shown, o.max_response_bytes));
    } else if (rc == CURLE_OPERATION_TIMEDOUT &&
               (!has_deadline || Clock::now() + std::chrono::milliseconds(5) < deadline)) {
      failure = fmt::format("cannot reach {}: {}", shown, curl_message);  // the connect timeout
      retry = true;
    } else if (rc == CURLE_OPERATION_TIMEDOUT) {
      throw timed_out();
    } else if (rc != CURLE_OK) {
      const std::string detail = curl_message[0] != '\0' ? curl_message : api.easy_strerror(rc);
      failure = rc == CURLE_PARTIAL_FILE ? fmt::format("reply from {} truncated: {}", shown, detail)
                                         : fmt::format("cannot reach {}: {}", shown, detail);
      retry = is_retryable_curl_error(rc);
    } else {
      reply.status = status;
      reply.body = std::move(transfer.body);
      if (!llm::is_retryable_status(status) || attempt > o.max_retries) return reply;
      retry = true;
      curl_off_t after = 0;
      if (api.easy_getinfo(h, CURLINFO_RETRY_AFTER, &after) == CURLE_OK && after > 0)
        retry_after = static_cast<double>(after);
    }

    if (!failure.empty() && (!retry || attempt > o.max_retries))
      throw std::runtime_error(attempt > 1 ? fmt::format("{} ({} attempts)", failure, attempt) : failure);
    const double wait = retry_delay(o, attempt, retry_after);
    if (has_deadline && Clock::now() + std::chrono::duration<double>(wait) >= deadline) {
      if (!failure.empty())
        throw std::runtime_error(fmt::format("{} ({} attempts; no time left in the {:g} s timeout for another)",
                                             failure, attempt, o.timeout_seconds));
      return reply;  // the last status is the answer
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(wait));
  }
}

}  // namespace nesy::perception
