#pragma once

// When the HTTP backend tries again, and how long it waits first (docs/llm.md, "Retries").
// Pure functions of the settings and the failed attempt, so the policy is testable without
// a server.

#include <optional>

#include "llm/http_settings.h"

namespace nesy::llm {

// 429 (rate limited) and the 5xx statuses that mean "overloaded or restarting". Every
// other status is an answer: a 400 or 401 is not going to change on its own.
[[nodiscard]] bool is_retryable_status(long http_status);

// The wait before retry `retry` (1 = the first retry). `unit_random` in [0, 1) picks the
// jitter, so clients that failed together do not retry together: the result lies in
// [d/2, d] with d = min(cap, base * 2^(retry-1)). A server's Retry-After (seconds, as
// libcurl parsed it from either header form) replaces it, capped at retry_after_cap_seconds.
[[nodiscard]] double retry_delay_seconds(const HttpSettings& settings, int retry, double unit_random,
                                         std::optional<double> retry_after_seconds = std::nullopt);

}  // namespace nesy::llm
