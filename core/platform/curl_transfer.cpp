#include "platform/curl_transfer.h"

#include <fmt/format.h>

#include <algorithm>

#include "platform/curl_library.h"

namespace nesy::platform {
namespace {

const CurlLibrary& curl_api() {
  return *curl_library();  // callers have loaded it before any use
}

std::size_t on_body(char* data, std::size_t size, std::size_t count, void* user) {
  auto* reply = static_cast<CappedBody*>(user);
  const std::size_t bytes = size * count;
  // Refused before appending, so memory never holds more than the cap.
  if (bytes > reply->cap - reply->body.size()) {
    reply->cap_exceeded = true;
    return CURL_WRITEFUNC_ERROR;
  }
  reply->body.append(data, bytes);
  if (reply->on_data) reply->on_data(std::string_view(data, bytes));
  return bytes;
}

// At least 1 ms, since 0 means "none" to libcurl.
long millis(double seconds) {
  return std::max(1L, static_cast<long>(seconds * 1000.0));
}

}  // namespace

void CurlDeleter::operator()(CURL* h) const {
  curl_api().easy_cleanup(h);
}
void CurlDeleter::operator()(CURLU* u) const {
  curl_api().url_cleanup(u);
}
void CurlDeleter::operator()(curl_slist* s) const {
  curl_api().slist_free_all(s);
}
void CurlDeleter::operator()(char* s) const {
  curl_api().free(s);
}

void set_post_options(CURL* h, const CurlPost& post) {
  const CurlLibrary& api = curl_api();
  api.easy_setopt(h, CURLOPT_CURLU, post.url);
  api.easy_setopt(h, CURLOPT_PROTOCOLS_STR, "http,https");
  api.easy_setopt(h, CURLOPT_HTTPHEADER, post.headers);
  api.easy_setopt(h, CURLOPT_POST, 1L);
  api.easy_setopt(h, CURLOPT_POSTFIELDS, post.body->data());
  api.easy_setopt(h, CURLOPT_POSTFIELDSIZE_LARGE, static_cast<curl_off_t>(post.body->size()));
  api.easy_setopt(h, CURLOPT_USERAGENT, post.user_agent.c_str());
  api.easy_setopt(h, CURLOPT_ACCEPT_ENCODING, "");  // whatever this libcurl can decompress
  api.easy_setopt(h, CURLOPT_NOSIGNAL, 1L);         // timeouts without SIGALRM: clients run on worker threads
  api.easy_setopt(h, CURLOPT_SSL_VERIFYPEER, 1L);
  api.easy_setopt(h, CURLOPT_SSL_VERIFYHOST, 2L);
  api.easy_setopt(h, CURLOPT_ERRORBUFFER, post.error_buffer);
  api.easy_setopt(h, CURLOPT_WRITEFUNCTION, on_body);
  api.easy_setopt(h, CURLOPT_WRITEDATA, post.reply);
  // Refuses an announced oversize reply before its body arrives; on_body catches the rest.
  api.easy_setopt(h, CURLOPT_MAXFILESIZE_LARGE, static_cast<curl_off_t>(post.reply->cap));
}

void set_post_body(CURL* h, const std::string* body) {
  curl_api().easy_setopt(h, CURLOPT_POSTFIELDS, body->data());
  curl_api().easy_setopt(h, CURLOPT_POSTFIELDSIZE_LARGE, static_cast<curl_off_t>(body->size()));
}

CURLcode perform(CURL* h, const std::atomic<bool>* cancel, bool& cancelled) {
  const CurlLibrary& api = curl_api();
  cancelled = false;
  if (cancel == nullptr) return api.easy_perform(h);
  CURLM* multi = api.multi_init();
  if (multi == nullptr) return CURLE_OUT_OF_MEMORY;
  CURLcode result = CURLE_OK;
  if (api.multi_add_handle(multi, h) != CURLM_OK) {
    api.multi_cleanup(multi);
    return CURLE_FAILED_INIT;
  }
  for (;;) {
    int running = 0;
    if (api.multi_perform(multi, &running) != CURLM_OK) {
      result = CURLE_FAILED_INIT;
      break;
    }
    if (running == 0) {
      int left = 0;
      while (const CURLMsg* message = api.multi_info_read(multi, &left)) {
        if (message->msg == CURLMSG_DONE) result = message->data.result;
      }
      break;
    }
    if (cancel->load()) {
      cancelled = true;
      result = CURLE_ABORTED_BY_CALLBACK;
      break;
    }
    (void)api.multi_poll(multi, nullptr, 0, 20, nullptr);
  }
  api.multi_remove_handle(multi, h);
  api.multi_cleanup(multi);
  return result;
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

void set_attempt_timeouts(CURL* h, bool has_deadline, double remaining_seconds, double connect_timeout_seconds) {
  const CurlLibrary& api = curl_api();
  api.easy_setopt(h, CURLOPT_TIMEOUT_MS, has_deadline ? millis(remaining_seconds) : 0L);
  api.easy_setopt(
      h, CURLOPT_CONNECTTIMEOUT_MS,
      millis(has_deadline ? std::min(remaining_seconds, connect_timeout_seconds) : connect_timeout_seconds));
}

std::string transfer_failure_message(CURLcode rc, const std::string& shown_url, const char* error_buffer) {
  // libcurl (7.88) answers a reply whose headers pass its 100 KB limit with "Out of memory",
  // which sends an operator looking at the wrong machine.
  if (rc == CURLE_OUT_OF_MEMORY) {
    return fmt::format("the reply from {} could not be read: its headers are larger than libcurl accepts "
                       "(100 KB in all), or this process ran out of memory",
                       shown_url);
  }
  const std::string detail = error_buffer[0] != '\0' ? error_buffer : curl_api().easy_strerror(rc);
  return rc == CURLE_PARTIAL_FILE ? fmt::format("reply from {} truncated: {}", shown_url, detail)
                                  : fmt::format("cannot reach {}: {}", shown_url, detail);
}

}  // namespace nesy::platform
