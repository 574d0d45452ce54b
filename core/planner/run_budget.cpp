#include "planner/run_budget.h"

#include <algorithm>
#include "planner/search.h"
#include "platform/process_memory.h"

namespace nesy::planner {

namespace {
// The resident set is read from /proc (a system call): often enough that memory growing at
// a few GB/s overshoots a limit by a few megabytes, rarely enough to cost nothing.
constexpr auto kResidentReadInterval = std::chrono::milliseconds(2);
}  // namespace

RunBudget::RunBudget(const SearchLimits& limits)
    : time_seconds_(limits.time_seconds),
      memory_bytes_(limits.memory_bytes),
      cancel_(limits.cancel),
      start_(std::chrono::steady_clock::now()),
      last_resident_read_(start_),
      start_resident_(platform::resident_bytes()) {}

LimitKind RunBudget::check() {
  if (hit_ != LimitKind::None) return hit_;
  if (cancel_ != nullptr && cancel_->load(std::memory_order_relaxed)) return hit_ = LimitKind::Cancelled;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_resident_read_ >= kResidentReadInterval) {
    last_resident_read_ = now;
    const std::size_t resident = platform::resident_bytes();
    peak_resident_growth_ =
        std::max(peak_resident_growth_, resident > start_resident_ ? resident - start_resident_ : 0);
  }
  if (memory_bytes_ != 0 && std::max(table_bytes_, peak_resident_growth_) > memory_bytes_) {
    return hit_ = LimitKind::Memory;
  }
  if (time_seconds_ > 0 && std::chrono::duration<double>(now - start_).count() > time_seconds_) {
    return hit_ = LimitKind::Time;
  }
  return LimitKind::None;
}

void RunBudget::note_table_bytes(std::size_t bytes) {
  table_bytes_ = bytes;
  if (memory_bytes_ != 0 && bytes > memory_bytes_) stop(LimitKind::Memory);
}

double RunBudget::elapsed_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

double RunBudget::seconds_left() const {
  if (time_seconds_ <= 0) return 0;
  return std::max(0.001, time_seconds_ - elapsed_seconds());
}

}  // namespace nesy::planner
