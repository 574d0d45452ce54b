#include "llm/http_backend.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <optional>
#include <thread>
#include <utility>

#include <absl/strings/ascii.h>
#include <absl/strings/match.h>
#include <absl/strings/str_replace.h>

#include "about/build_info.h"
#include "llm/chat_stream.h"
#include "llm/image_fit.h"
#include "llm/openai_wire.h"
#include "llm/provider.h"
#include "llm/wire_parameters.h"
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

// The key's value, read from the environment at each call; "" when unset. Kept only to
// send it and to blank it out of anything a server says back.
std::string api_key(const HttpSettings& s) {
  if (s.api_key_env.empty()) return {};
  const char* key = std::getenv(s.api_key_env.c_str());
  return key == nullptr ? std::string() : std::string(key);
}

// A server may echo the key (in an error about it, in a reply): it never goes further.
std::string redacted(std::string text, const std::string& key) {
  return platform::without_credentials(std::move(text), key);
}

// The key blanked out of a stream's pieces, also when it arrives cut across two of them: the
// end of what has come that could begin the key is held back until the next piece (or the
// stream's end) shows whether it does.
class StreamRedactor {
 public:
  explicit StreamRedactor(const std::string& key) : key_(key) {}
  // What of `piece` (and of what was held back) can be shown now.
  std::string next(const std::string& piece) {
    if (key_.size() < 4) return piece;
    std::string text = redacted(held_ + piece, key_);
    std::size_t hold = std::min(text.size(), key_.size() - 1);
    while (hold > 0 && text.compare(text.size() - hold, hold, key_, 0, hold) != 0) --hold;
    held_ = text.substr(text.size() - hold);
    text.resize(text.size() - hold);
    return text;
  }
  // What is still held back, at the stream's end: not the key, only the start of it.
  std::string rest() { return std::exchange(held_, std::string()); }

 private:
  const std::string& key_;
  std::string held_;
};

// Request headers. The key goes from the environment into the list that curl sends.
platform::CurlHeaders make_headers(const HttpSettings& s, const std::string& key) {
  curl_slist* list = nullptr;
  const auto add = [&list](const std::string& line) { list = curl_api().slist_append(list, line.c_str()); };
  add("Content-Type: application/json");
  add("Accept: application/json, text/event-stream");
  add("Expect:");  // no 100-continue round trip before the body
  if (!key.empty()) {
    const bool bearer = s.api_key_header == "Authorization" || s.api_key_header.empty();
    add(bearer ? "Authorization: Bearer " + key : s.api_key_header + ": " + key);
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

// An error that says the model takes no images (llama.cpp without a projector, a text
// model behind vLLM or OpenAI): re-asking cannot help, choosing another model can.
bool refuses_images(long status, const std::string& server) {
  if (status < 400 || status >= 600 || status == 401 || status == 403 || status == 413 || status == 429) return false;
  const std::string m = absl::AsciiStrToLower(server);
  // An image refused for its size ("image exceeds 5 MB maximum") is not a model without vision.
  for (const char* size : {"exceed", "too large", "too big", "maximum", "max allowed"})
    if (absl::StrContains(m, size)) return false;
  return absl::StrContains(m, "image") || absl::StrContains(m, "vision") || absl::StrContains(m, "multimodal") ||
         absl::StrContains(m, "mmproj");
}

// The request as it goes on the wire: its images fitted to the provider's limits.
struct WireRequest {
  Request request;
  std::vector<std::string> notes;
  std::string error;
};

WireRequest fit_images(const Request& request, const Provider& provider, const std::string& detail) {
  WireRequest out;
  out.request.messages = request.messages;
  ImageLimits limits{provider.max_image_edge, provider.max_image_bytes};
  if (detail == "low") limits.max_edge = std::min(limits.max_edge, 512);
  for (Message& m : out.request.messages) {
    for (Image& image : m.images) {
      FittedImage fitted = fit_image(image, limits);
      if (!fitted.error.empty()) {
        out.error = fitted.error;
        return out;
      }
      if (!fitted.note.empty()) out.notes.push_back(std::move(fitted.note));
      image = std::move(fitted.image);
    }
  }
  return out;
}

bool has_images(const Request& request) {
  for (const Message& m : request.messages)
    if (!m.images.empty()) return true;
  return false;
}

// Pieces of a streamed reply closer together than this are kept as one (the live preview
// sees every piece): a cassette then holds about 20 a second, not one per token.
constexpr double kStreamMergeSeconds = 0.05;

}  // namespace

HttpBackend::HttpBackend(HttpSettings settings) : settings_(std::move(settings)) {}

std::vector<std::string> HttpBackend::learnt(const std::string& model) const {
  const std::lock_guard lock(mutex_);
  const auto it = refused_.find(model);
  return it == refused_.end() ? std::vector<std::string>() : it->second;
}

void HttpBackend::remember(const std::string& model, const std::string& parameter) {
  const std::lock_guard lock(mutex_);
  std::vector<std::string>& refused = refused_[model];
  if (std::find(refused.begin(), refused.end(), parameter) == refused.end()) refused.push_back(parameter);
}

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
  const Provider* provider = resolve_provider(settings_.provider, settings_.base_url);
  if (provider == nullptr) {
    return failure(kTransportError,
                   fmt::format("unknown provider '{}' (one of: {})", settings_.provider, provider_ids()), 0, 0);
  }
  const Endpoint endpoint = make_endpoint(settings_);
  if (!endpoint.error.empty()) return failure(kTransportError, endpoint.error, 0, 0);
  const platform::CurlHandle curl(curl_api().easy_init());
  if (!curl) return failure(kTransportError, "cannot initialise libcurl", 0, 0);
  const std::string key = api_key(settings_);
  const platform::CurlHeaders headers = make_headers(settings_, key);
  const std::string user_agent = "nesyplan/" + about::version();
  const std::string& model = settings_.model;

  WireRequest wire_request = fit_images(request, *provider, settings_.image_detail);
  if (!wire_request.error.empty()) return failure(kTransportError, wire_request.error, 0, 0);
  wire_request.request.temperature = request.temperature;
  wire_request.request.max_tokens = request.max_tokens;
  wire_request.request.stop = request.stop;
  wire_request.request.json_mode = request.json_mode;
  std::vector<std::string> notes = std::move(wire_request.notes);

  WireParameters parameters = initial_parameters(request, settings_, *provider);
  for (const std::string& parameter : learnt(model)) {
    std::string unused;
    (void)adapt(parameters, parameter, model, unused);
  }
  std::string body = wire::chat_request_body(wire_request.request, model, parameters);
  const bool sends_images = has_images(request);

  platform::CappedBody reply;
  reply.cap = settings_.max_response_bytes;
  char curl_message[CURL_ERROR_SIZE] = {};

  CURL* h = curl.get();
  platform::set_post_options(h, {endpoint.url.get(), headers.get(), &body, user_agent, curl_message, &reply});

  const std::string& url = endpoint.shown;
  const auto cancelled = [&](int attempts) { return failure(kCancelled, "request cancelled", 0, attempts); };
  const auto timed_out = [&](int attempts) {
    return failure(kTransportError, fmt::format("no reply from {} within {:g} s", url, request.timeout_seconds), 0,
                   attempts);
  };

  std::vector<std::string> adapted;  // parameters left out during this call, each once
  int retries = 0;
  for (int attempt = 1;; ++attempt) {
    if (is_cancelled()) return cancelled(attempt - 1);
    const double remaining = has_deadline ? seconds_between(Clock::now(), deadline) : 0;
    if (has_deadline && remaining <= 0) return timed_out(attempt - 1);
    platform::set_attempt_timeouts(h, has_deadline, remaining, settings_.connect_timeout_seconds);
    reply.reset();
    curl_message[0] = '\0';

    // A streamed reply is read as it arrives; every piece goes to the caller at once.
    const auto attempt_start = Clock::now();
    std::vector<StreamDelta> pieces;
    double first_token = -1;
    StreamRedactor text_redactor(key), reasoning_redactor(key);
    const auto show = [&](std::string text, std::string reasoning) {
      if (text.empty() && reasoning.empty()) return;
      const double at = seconds_between(attempt_start, Clock::now());
      if (first_token < 0) first_token = at;
      StreamDelta piece{at, std::move(text), std::move(reasoning)};
      if (request.on_stream) request.on_stream(piece);
      if (!pieces.empty() && at - pieces.back().at_seconds < kStreamMergeSeconds) {
        pieces.back().text += piece.text;
        pieces.back().reasoning += piece.reasoning;
      } else {
        pieces.push_back(std::move(piece));
      }
    };
    wire::ChatStreamReader stream([&](const std::string& text, const std::string& reasoning) {
      show(text_redactor.next(text), reasoning_redactor.next(reasoning));
    });
    bool sniffed = false, is_stream = false;
    // An event stream starts with a field or a comment; anything else (a JSON error, a
    // server that ignored `stream`, an HTML page) is read as one body.
    const auto sniff = [&](bool at_end) {
      const std::size_t first = reply.body.find_first_not_of(" \t\r\n");
      if (first == std::string::npos || (!at_end && reply.body.size() - first < 6)) return;
      const std::string_view head = std::string_view(reply.body).substr(first);
      sniffed = true;
      is_stream = head.starts_with(":") || head.starts_with("data:") || head.starts_with("event:") ||
                  head.starts_with("id:") || head.starts_with("retry:");
      if (is_stream) (void)stream.feed(reply.body);
    };
    reply.on_data = [&](std::string_view bytes) {
      if (!parameters.stream) return;
      if (!sniffed) return sniff(false);
      if (is_stream) (void)stream.feed(bytes);
    };
    bool was_cancelled = false;
    const CURLcode rc = platform::perform(h, request.cancel, was_cancelled);
    long status = 0;
    curl_api().easy_getinfo(h, CURLINFO_RESPONSE_CODE, &status);

    Result outcome;
    bool retry = false;
    std::optional<double> retry_after;
    if (was_cancelled) return cancelled(attempt);
    if (reply.cap_exceeded || rc == CURLE_FILESIZE_EXCEEDED) {
      return failure(kTransportError,
                     fmt::format("response from {} exceeded {} bytes", url, settings_.max_response_bytes), status,
                     attempt);
    }
    if (rc != CURLE_OK && !pieces.empty()) {
      // Part of the answer was shown: sending again would show another. A broken stream
      // is a failure, never a shorter answer.
      return failure(kTransportError,
                     fmt::format("the stream from {} broke off: {}", url,
                                 platform::transfer_failure_message(rc, url, curl_message)),
                     status, attempt);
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
      if (parameters.stream && !sniffed) sniff(true);
      Result parsed = is_stream ? stream.finish() : wire::parse_chat_reply(reply.body);
      if (!parsed.ok()) {
        parsed.error.message = redacted(fmt::format("{} (from {})", parsed.error.message, url), key);
        parsed.error.http_status = static_cast<int>(status);
        parsed.error.attempts = attempt;
        return parsed;
      }
      Response& response = *parsed.response;
      response.text = redacted(std::move(response.text), key);
      response.reasoning = redacted(std::move(response.reasoning), key);
      if (response.model.empty()) response.model = model;
      response.backend = name();
      response.simulated = false;
      response.latency_seconds = seconds_between(start, Clock::now());
      if (response.streamed) {
        show(text_redactor.rest(), reasoning_redactor.rest());
        response.first_token_seconds = std::max(0.0, first_token);
        response.stream = std::move(pieces);
      }
      // The request's notes first, then what reading the reply found (impossible usage).
      notes.insert(notes.end(), response.notes.begin(), response.notes.end());
      response.notes = std::move(notes);
      return parsed;
    } else {
      const platform::ServerError server = platform::server_error(reply.body);
      const std::string said = redacted(server.message, key);
      if (const auto refused = refused_parameter(status, reply.body, parameters);
          refused && std::find(adapted.begin(), adapted.end(), *refused) == adapted.end()) {
        std::string note;
        if (adapt(parameters, *refused, model, note)) {
          // Not a retry: the server told us how to ask. Sent again at once, and
          // remembered, so the next request of this model asks that way first.
          adapted.push_back(*refused);
          remember(model, *refused);
          notes.push_back(note + (said.empty() ? "" : " (" + said + ")"));
          body = wire::chat_request_body(wire_request.request, model, parameters);
          platform::set_post_body(h, &body);
          continue;
        }
      }
      std::string message = fmt::format("HTTP {} from {}", status, url);
      if (!said.empty()) message += ": " + said;
      if (sends_images && refuses_images(status, server.message)) {
        return failure(
            kNeedsVision,
            fmt::format("model '{}' does not take images ({}); choose a vision model for describe", model, message),
            status, attempt);
      }
      if ((status == 401 || status == 403) && key.empty() && !settings_.api_key_env.empty())
        message += fmt::format(" (environment variable {} is not set)", settings_.api_key_env);
      outcome = failure(kTransportError, std::move(message), status, attempt);
      retry = platform::is_retryable_status(status);
      curl_off_t after = 0;
      if (curl_api().easy_getinfo(h, CURLINFO_RETRY_AFTER, &after) == CURLE_OK && after > 0)
        retry_after = static_cast<double>(after);
    }

    if (!retry) return outcome;
    if (++retries > settings_.max_retries) {
      if (attempt > 1) outcome.error.message += fmt::format(" ({} attempts)", attempt);
      return outcome;
    }
    const double wait =
        platform::retry_delay_seconds(backoff(settings_), retries, platform::retry_jitter(), retry_after);
    if (has_deadline && Clock::now() + std::chrono::duration<double>(wait) >= deadline) {
      outcome.error.message += fmt::format(" ({} attempt{}; no time left in the {:g} s timeout for another)", attempt,
                                           attempt == 1 ? "" : "s", request.timeout_seconds);
      return outcome;
    }
    if (!sleep_unless_cancelled(wait, request.cancel)) return cancelled(attempt);
  }
}

}  // namespace nesy::llm
