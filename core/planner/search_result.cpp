#include "planner/search_result.h"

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

}  // namespace nesy::planner
