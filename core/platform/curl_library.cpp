#include "platform/curl_library.h"

#include "platform/shared_library.h"

namespace nesy::platform {
namespace {

struct Loaded {
  SharedLibrary library{"libcurl.so.4"};
  CurlLibrary api;
  bool ok = false;

  Loaded() {
    CurlLibrary& a = api;
    SharedLibrary& l = library;
    ok = l.loaded() && l.resolve(a.global_init, "curl_global_init") && l.resolve(a.easy_init, "curl_easy_init") &&
         l.resolve(a.easy_cleanup, "curl_easy_cleanup") && l.resolve(a.easy_setopt, "curl_easy_setopt") &&
         l.resolve(a.easy_perform, "curl_easy_perform") && l.resolve(a.easy_getinfo, "curl_easy_getinfo") &&
         l.resolve(a.easy_strerror, "curl_easy_strerror") && l.resolve(a.slist_append, "curl_slist_append") &&
         l.resolve(a.slist_free_all, "curl_slist_free_all") && l.resolve(a.free, "curl_free") &&
         l.resolve(a.url, "curl_url") && l.resolve(a.url_cleanup, "curl_url_cleanup") &&
         l.resolve(a.url_set, "curl_url_set") && l.resolve(a.url_get, "curl_url_get") &&
         l.resolve(a.url_strerror, "curl_url_strerror") && l.resolve(a.multi_init, "curl_multi_init") &&
         l.resolve(a.multi_add_handle, "curl_multi_add_handle") &&
         l.resolve(a.multi_remove_handle, "curl_multi_remove_handle") &&
         l.resolve(a.multi_perform, "curl_multi_perform") && l.resolve(a.multi_poll, "curl_multi_poll") &&
         l.resolve(a.multi_info_read, "curl_multi_info_read") && l.resolve(a.multi_cleanup, "curl_multi_cleanup");
    // curl_global_init is not thread-safe on every libcurl build; here it runs once,
    // inside a function-local static's initialisation, before any handle exists.
    if (ok) ok = a.global_init(CURL_GLOBAL_DEFAULT) == CURLE_OK;
  }
};

}  // namespace

const CurlLibrary* curl_library(std::string* error) {
  static const Loaded loaded;
  if (!loaded.ok) {
    if (error != nullptr) {
      *error = loaded.library.error().empty() ? "libcurl failed to initialise" : loaded.library.error();
    }
    return nullptr;
  }
  return &loaded.api;
}

}  // namespace nesy::platform
