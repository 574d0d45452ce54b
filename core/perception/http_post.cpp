#include "perception/http_post.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <optional>
#include <stdexcept>
#include <thread>

#include "about/build_info.h"
#include "platform/curl_library.h"
#include "platform/curl_transfer.h"
#include "platform/http_retry.h"

namespace nesy::perception {
namespace {

using Clock = std::chrono::steady_clock;

const platform::CurlLibrary& curl_api() {
  return *platform::curl_library();  // http_post checks it loaded before any use
}

double retry_delay(const HttpPostOptions& o, int retry, std::optional<double> retry_after) {
  const platform::RetryBackoff backoff{o.backoff_base_seconds, o.backoff_cap_seconds, o.retry_after_cap_seconds};
  return platform::retry_delay_seconds(backoff, retry, platform::retry_jitter(), retry_after);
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
  if (platform::curl_library(&load_error) == nullptr)
    throw std::runtime_error("the HTTP detector needs libcurl: " + load_error);
  const platform::CurlUrl url(curl_api().url());
  if (const CURLUcode rc = curl_api().url_set(url.get(), CURLUPART_URL, o.url.c_str(), 0); rc != CURLUE_OK)
    throw std::runtime_error(fmt::format("invalid detector URL: {}", curl_api().url_strerror(rc)));
  HttpPostReply reply;
  reply.shown_url = platform::shown_url(url.get());
  const std::string& shown = reply.shown_url;

  curl_slist* list = nullptr;
  const auto add = [&list](const std::string& line) { list = curl_api().slist_append(list, line.c_str()); };
  add("Content-Type: " + o.content_type);
  add("Accept: application/json");
  add("Expect:");  // no 100-continue round trip before a multi-megabyte image
  for (const auto& [name, value] : o.headers) add(name + ": " + value);
  const platform::CurlHeaders headers(list);

  const platform::CurlHandle curl(curl_api().easy_init());
  if (!curl) throw std::runtime_error("cannot initialise libcurl");
  const std::string user_agent = "nesyplan/" + about::version();
  platform::CappedBody transfer;
  transfer.cap = o.max_response_bytes;
  char curl_message[CURL_ERROR_SIZE] = {};

  CURL* h = curl.get();
  const auto& api = curl_api();
  platform::set_post_options(h, {url.get(), headers.get(), &body, user_agent, curl_message, &transfer});

  const auto timed_out = [&] {
    return std::runtime_error(fmt::format("no reply from {} within {:g} s", shown, o.timeout_seconds));
  };
  for (int attempt = 1;; ++attempt) {
    const double remaining = has_deadline ? std::chrono::duration<double>(deadline - Clock::now()).count() : 0;
    if (has_deadline && remaining <= 0) throw timed_out();
    platform::set_attempt_timeouts(h, has_deadline, remaining, o.connect_timeout_seconds);
    transfer.reset();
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
      failure = platform::transfer_failure_message(rc, shown, curl_message);
      retry = platform::is_retryable_curl_error(rc);
    } else {
      reply.status = status;
      reply.body = std::move(transfer.body);
      if (!platform::is_retryable_status(status) || attempt > o.max_retries) return reply;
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
