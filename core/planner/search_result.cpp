#include "planner/search_result.h"

#include <nlohmann/json.hpp>

namespace nesy::planner {

const char* to_string(SearchStatus status) {
  switch (status) {
    case SearchStatus::Solved:
      return "solved";
    case SearchStatus::Unsolvable:
      return "unsolvable";
    case SearchStatus::Limit:
      return "limit";
    case SearchStatus::Error:
      return "error";
  }
  return "error";
}

const char* to_string(LimitKind limit) {
  switch (limit) {
    case LimitKind::None:
      return "none";
    case LimitKind::Time:
      return "time";
    case LimitKind::Memory:
      return "memory";
    case LimitKind::Expansions:
      return "expansion";
    case LimitKind::Cancelled:
      return "cancellation";
  }
  return "none";
}

nlohmann::json to_json(const SearchResult& result) {
  const SearchStatistics& s = result.stats;
  nlohmann::json j{{"status", to_string(result.status)},
                   {"plan", result.plan},
                   {"cost", result.cost},
                   {"expanded", s.expanded},
                   {"generated", s.generated},
                   {"evaluated", s.evaluated},
                   {"search_time_s", s.search_seconds},
                   {"search_cpu_s", s.search_cpu_seconds},
                   {"peak_search_memory_bytes", s.peak_memory_bytes},
                   {"peak_resident_growth_bytes", s.peak_resident_growth_bytes},
                   {"state_variables", s.state_variables},
                   {"state_bits", s.state_bits},
                   {"planner", result.planner}};
  if (s.initial_h) j["initial_h"] = *s.initial_h;
  if (result.status == SearchStatus::Limit) j["limit"] = to_string(result.limit);
  if (!result.explanation.empty()) j["explanation"] = result.explanation;
  return j;
}

}  // namespace nesy::planner
