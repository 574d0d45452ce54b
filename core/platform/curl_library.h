#pragma once

// libcurl's functions, from the library loaded on first use rather than linked: every
// `nesyplan` start would otherwise pay for libcurl's 30 dependent libraries
// (platform/shared_library.h). The declarations, types and constants still come from
// <curl/curl.h>, so calls are checked against the real signatures.

#include <curl/curl.h>

#include <string>

namespace nesy::platform {

struct CurlLibrary {
  decltype(&::curl_global_init) global_init = nullptr;
  decltype(&::curl_easy_init) easy_init = nullptr;
  decltype(&::curl_easy_cleanup) easy_cleanup = nullptr;
  decltype(&::curl_easy_setopt) easy_setopt = nullptr;
  decltype(&::curl_easy_perform) easy_perform = nullptr;
  decltype(&::curl_easy_getinfo) easy_getinfo = nullptr;
  decltype(&::curl_easy_strerror) easy_strerror = nullptr;
  decltype(&::curl_slist_append) slist_append = nullptr;
  decltype(&::curl_slist_free_all) slist_free_all = nullptr;
  decltype(&::curl_free) free = nullptr;
  decltype(&::curl_url) url = nullptr;
  decltype(&::curl_url_cleanup) url_cleanup = nullptr;
  decltype(&::curl_url_set) url_set = nullptr;
  decltype(&::curl_url_get) url_get = nullptr;
  decltype(&::curl_url_strerror) url_strerror = nullptr;
  // The multi interface, for a transfer that must stop within milliseconds of a cancel.
  decltype(&::curl_multi_init) multi_init = nullptr;
  decltype(&::curl_multi_add_handle) multi_add_handle = nullptr;
  decltype(&::curl_multi_remove_handle) multi_remove_handle = nullptr;
  decltype(&::curl_multi_perform) multi_perform = nullptr;
  decltype(&::curl_multi_poll) multi_poll = nullptr;
  decltype(&::curl_multi_info_read) multi_info_read = nullptr;
  decltype(&::curl_multi_cleanup) multi_cleanup = nullptr;
};

// libcurl (libcurl.so.4), loaded and globally initialised once, thread-safely; nullptr
// when it cannot be loaded, with the reason in `error`.
[[nodiscard]] const CurlLibrary* curl_library(std::string* error = nullptr);

}  // namespace nesy::platform
