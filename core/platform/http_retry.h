#pragma once

// When an HTTP client tries again, and how long it waits first: the policy shared by the LLM
// backend (docs/llm.md, "Retries") and perception's HTTP detector (docs/perception.md). Pure
// functions of the back-off settings and the failed attempt, so the policy is testable
// without a server.

#include <optional>

namespace nesy::platform {

// The back-off knobs; each client keeps its own defaults and copies them in.
struct RetryBackoff {
  // Back-off before retry n (1-based): a random time in [d/2, d], d = min(cap, base * 2^(n-1)).
  double backoff_base_seconds = 1.0;
  double backoff_cap_seconds = 30.0;
  // A server's Retry-After replaces the back-off; longer requests are shortened to this.
  double retry_after_cap_seconds = 60.0;
};

// 429 (rate limited) and the 5xx statuses that mean "overloaded or restarting". Every
// other status is an answer: a 400 or 401 is not going to change on its own.
[[nodiscard]] bool is_retryable_status(long http_status);

// The wait before retry `retry` (1 = the first retry). `unit_random` in [0, 1) picks the
// jitter, so clients that failed together do not retry together: the result lies in
// [d/2, d] with d = min(cap, base * 2^(retry-1)). A server's Retry-After (seconds, as
// libcurl parsed it from either header form) replaces it, capped at retry_after_cap_seconds.
[[nodiscard]] double retry_delay_seconds(const RetryBackoff& backoff, int retry, double unit_random,
                                         std::optional<double> retry_after_seconds = std::nullopt);

// A uniform draw from [0, 1), from a generator per thread seeded at random: the jitter for
// retry_delay_seconds.
[[nodiscard]] double retry_jitter();

}  // namespace nesy::platform
