#include "exec/dispatch_result.h"

#include <fmt/format.h>

namespace nesy::exec {

const char* to_string(DispatchFault fault) {
  switch (fault) {
    case DispatchFault::None:
      return "none";
    case DispatchFault::Connection:
      return "connection";
    case DispatchFault::ProtectiveStop:
      return "protective-stop";
    case DispatchFault::EmergencyStop:
      return "emergency-stop";
    case DispatchFault::Timeout:
      return "timeout";
    case DispatchFault::PositionMismatch:
      return "position-mismatch";
    case DispatchFault::Refused:
      return "refused";
    case DispatchFault::Cancelled:
      return "cancelled";
  }
  return "?";
}

const char* to_string(DispatchLogEntry::Kind kind) {
  using K = DispatchLogEntry::Kind;
  switch (kind) {
    case K::Info:
      return "info";
    case K::Gate:
      return "gate";
    case K::Sent:
      return "sent";
    case K::State:
      return "state";
    case K::Confirmed:
      return "confirmed";
    case K::Fault:
      return "fault";
    case K::Stop:
      return "stop";
  }
  return "?";
}

std::string format_log_entry(const DispatchLogEntry& entry) {
  std::string text = entry.text;
  if (const auto nl = text.find('\n'); nl != std::string::npos && nl + 1 < text.size())
    text = text.substr(0, nl) + " …";
  while (!text.empty() && text.back() == '\n') text.pop_back();
  std::string where = entry.arm;
  if (entry.step >= 0) where += fmt::format("{}#{}", where.empty() ? "" : " ", entry.step);
  return fmt::format("[{:8.3f}] {}{}{}: {}{}", entry.seconds, to_string(entry.kind), where.empty() ? "" : " ", where,
                     text, entry.delivered ? "" : " (not delivered)");
}

std::optional<robot::Joints> DispatchResult::last_joints(const std::string& arm) const {
  const auto it = arms.find(arm);
  if (it == arms.end() || !it->second.observed) return std::nullopt;
  return it->second.state.actual_q;
}

std::vector<std::string> DispatchResult::scripts_sent(const std::string& arm) const {
  std::vector<std::string> out;
  for (const DispatchLogEntry& e : log)
    if ((e.kind == DispatchLogEntry::Kind::Sent || e.kind == DispatchLogEntry::Kind::Stop) && e.delivered &&
        e.arm == arm)
      out.push_back(e.text);
  return out;
}

}  // namespace nesy::exec
