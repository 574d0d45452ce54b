#pragma once

// HTTP backend settings for the suites that talk to the test server on 127.0.0.1: the
// server's URL, a test-only key variable, and back-off in milliseconds so retry tests
// stay fast (what they check is the count and order of attempts, not the waiting).

#include "llm/http_settings.h"
#include "support/http_test_server.h"

namespace nesy::test {

inline llm::HttpSettings test_http_settings(const HttpTestServer& server, const char* key_env,
                                            int max_retries = llm::HttpSettings{}.max_retries) {
  llm::HttpSettings s;
  s.base_url = server.base_url();
  s.model = "test-model";
  s.api_key_env = key_env;
  s.max_retries = max_retries;
  s.backoff_base_seconds = 0.005;
  s.backoff_cap_seconds = 0.02;
  return s;
}

}  // namespace nesy::test
