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
         l.resolve(a.url_strerror, "curl_url_strerror");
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
