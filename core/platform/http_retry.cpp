#include "platform/http_retry.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace nesy::platform {

bool is_retryable_status(long http_status) {
  switch (http_status) {
    case 429:
    case 500:
    case 502:
    case 503:
    case 504:
      return true;
    default:
      return false;
  }
}

double retry_delay_seconds(const RetryBackoff& backoff, int retry, double unit_random,
                           std::optional<double> retry_after_seconds) {
  if (retry_after_seconds) return std::clamp(*retry_after_seconds, 0.0, std::max(0.0, backoff.retry_after_cap_seconds));
  // The exponent is bounded before pow so a large retry count cannot overflow to inf.
  const double exponential = backoff.backoff_base_seconds * std::pow(2.0, std::clamp(retry - 1, 0, 60));
  const double ceiling = std::max(0.0, std::min(backoff.backoff_cap_seconds, exponential));
  return ceiling * (0.5 + 0.5 * std::clamp(unit_random, 0.0, 1.0));
}

double retry_jitter() {
  thread_local std::minstd_rand engine{std::random_device{}()};
  return std::uniform_real_distribution<double>(0.0, 1.0)(engine);
}

}  // namespace nesy::platform
