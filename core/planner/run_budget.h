#pragma once

// One planner run's limits, held from the first instruction of grounding to the last of
// search: a single clock and a single resident-set baseline for every phase (grounding,
// the task's tables, h^2, the heuristic's set-up and each evaluation, the search), so a
// 5 s / 500 MiB run stops near 5 s and 500 MiB whichever phase is running when it gets
// there. Each phase polls `exhausted()` in its inner loops; the poll is a counter
// increment, with the clock and the cancel flag read every few hundred polls and the
// resident set at most every few milliseconds. Once a limit is hit it stays hit, so every
// loop on the way out stops at its next poll. Not thread-safe: one per run.

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>

#include "planner/search_result.h"

namespace nesy::planner {

struct SearchLimits;

class RunBudget {
 public:
  // Starts the clock and takes the resident-set baseline now.
  explicit RunBudget(const SearchLimits& limits);

  // True once a limit is hit. `work` counts units of work since the last poll.
  [[nodiscard]] bool exhausted(std::uint64_t work = 1) {
    if (hit_ != LimitKind::None) return true;
    polls_ += work;
    if (polls_ < kPollsPerCheck) return false;
    polls_ = 0;
    return check() != LimitKind::None;
  }
  // Looks at the clock, the flag and the resident set now.
  LimitKind check();
  // A phase's own count of its tables (bytes); the memory limit applies to the larger of
  // this and the resident set's growth.
  void note_table_bytes(std::size_t bytes);
  // A limit the caller found itself (an expansion count).
  void stop(LimitKind limit) {
    if (hit_ == LimitKind::None) hit_ = limit;
  }

  [[nodiscard]] LimitKind hit() const { return hit_; }
  [[nodiscard]] double elapsed_seconds() const;
  // The time left under the limit, or 0 for none; never below a millisecond.
  [[nodiscard]] double seconds_left() const;
  [[nodiscard]] std::size_t peak_resident_growth() const { return peak_resident_growth_; }

 private:
  static constexpr std::uint64_t kPollsPerCheck = 256;

  double time_seconds_;
  std::size_t memory_bytes_;
  const std::atomic<bool>* cancel_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_resident_read_;
  std::size_t start_resident_;
  std::size_t peak_resident_growth_ = 0;
  std::size_t table_bytes_ = 0;
  std::uint64_t polls_ = 0;
  LimitKind hit_ = LimitKind::None;
};

}  // namespace nesy::planner
