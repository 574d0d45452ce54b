#include "llm/http_retry.h"

#include <algorithm>
#include <cmath>

namespace nesy::llm {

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

double retry_delay_seconds(const HttpSettings& settings, int retry, double unit_random,
                           std::optional<double> retry_after_seconds) {
  if (retry_after_seconds)
    return std::clamp(*retry_after_seconds, 0.0, std::max(0.0, settings.retry_after_cap_seconds));
  // The exponent is bounded before pow so a large retry count cannot overflow to inf.
  const double exponential = settings.backoff_base_seconds * std::pow(2.0, std::clamp(retry - 1, 0, 60));
  const double ceiling = std::max(0.0, std::min(settings.backoff_cap_seconds, exponential));
  return ceiling * (0.5 + 0.5 * std::clamp(unit_random, 0.0, 1.0));
}

}  // namespace nesy::llm
