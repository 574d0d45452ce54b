#include "perception/http_detector.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#include "perception/http_detector_wire.h"
#include "perception/http_post.h"
#include "platform/http_error_body.h"

namespace nesy::perception {
namespace {

HttpPostOptions post_options(const HttpDetectorSettings& s, bool& key_missing) {
  HttpPostOptions o;
  o.url = s.url;
  o.timeout_seconds = s.timeout_seconds;
  o.connect_timeout_seconds = s.connect_timeout_seconds;
  o.max_response_bytes = s.max_response_bytes;
  o.max_retries = s.max_retries;
  o.backoff_base_seconds = s.backoff_base_seconds;
  o.backoff_cap_seconds = s.backoff_cap_seconds;
  o.retry_after_cap_seconds = s.retry_after_cap_seconds;
  key_missing = false;
  if (!s.api_key_env.empty()) {
    const char* key = std::getenv(s.api_key_env.c_str());
    if (key != nullptr && *key != '\0') {
      const bool bearer = s.api_key_header.empty() || s.api_key_header == "Authorization";
      o.headers.emplace_back(bearer ? "Authorization" : s.api_key_header, bearer ? std::string("Bearer ") + key : key);
    } else {
      key_missing = true;
    }
  }
  for (const auto& header : s.extra_headers) o.headers.push_back(header);
  return o;
}

}  // namespace

HttpDetector::HttpDetector(HttpDetectorSettings settings) : settings_(std::move(settings)) {}

std::vector<Detection> HttpDetector::detect(const Frame& frame, const std::string& query) {
  if (const auto problem = check_frame(frame, false)) throw std::runtime_error(*problem);
  bool key_missing = false;
  const HttpPostOptions options = post_options(settings_, key_missing);
  const HttpPostReply reply = http_post(options, wire::detector_request_body(frame, query, settings_));

  if (reply.status < 200 || reply.status >= 300) {
    // The LLM backend's reader knows the usual error bodies, FastAPI's {"detail": …} too.
    const std::string server = platform::server_error_message(reply.body);
    std::string message = fmt::format("HTTP {} from {}", reply.status, reply.shown_url);
    if (!server.empty()) message += ": " + server;
    if ((reply.status == 401 || reply.status == 403) && key_missing)
      message += fmt::format(" (environment variable {} is not set)", settings_.api_key_env);
    if (reply.attempts > 1) message += fmt::format(" ({} attempts)", reply.attempts);
    throw std::runtime_error(message);
  }

  std::vector<Detection> found;
  try {
    found = wire::parse_detector_reply(reply.body, frame.colour.rows, frame.colour.cols, settings_.max_detections);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(fmt::format("invalid reply from {}: {}", reply.shown_url, e.what()));
  }
  std::erase_if(found, [&](const Detection& d) {
    return d.score < settings_.min_score ||
           (settings_.label_filter == LabelFilter::SubPhraseOfQuery && !wire::label_answers_query(d.label, query));
  });
  std::stable_sort(found.begin(), found.end(),
                   [](const Detection& a, const Detection& b) { return a.score > b.score; });
  return found;
}

}  // namespace nesy::perception
