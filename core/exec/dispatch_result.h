#pragma once

// What a dispatch to the arms did (issue 10): success, or the fault that halted both arms,
// with the step it happened at, what each arm was last seen doing, and the whole log (every
// script sent with its time, state summaries, faults). The pipeline keeps it in the session
// and replans from the observed joints.

#include <chrono>
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "exec/rtde_protocol.h"
#include "robot/ur_kinematics.h"

namespace nesy::exec {

inline constexpr const char* kDispatchFaultCode = "exec.fault";

enum class DispatchFault {
  None,
  Connection,        // a link could not be made or was lost, or RTDE went silent
  ProtectiveStop,    // a safety mode other than normal (protective, safeguard, reduced, fault, …)
  EmergencyStop,     // safety mode system or robot emergency stop
  Timeout,           // a step took longer than its allowance
  PositionMismatch,  // a segment ended away from its last waypoint
  Refused,           // the safety gate: nothing was sent
  Cancelled,         // the caller's cancel flag or stop_all()
};
// "protective-stop", …; "none".
[[nodiscard]] const char* to_string(DispatchFault fault);

using DispatchClock = std::chrono::steady_clock;

struct DispatchLogEntry {
  enum class Kind { Info, Gate, Sent, State, Confirmed, Fault, Stop };
  Kind kind = Kind::Info;
  DispatchClock::time_point time;
  double seconds = 0;     // since the dispatch began
  std::string arm;        // "" when about both
  int step = -1;          // index into the dispatch order (dispatch_steps), -1 when none
  std::string text;       // Sent / Stop: the exact script; otherwise a sentence
  bool delivered = true;  // Sent / Stop: false when the socket refused it
};
[[nodiscard]] const char* to_string(DispatchLogEntry::Kind kind);  // "sent", …
// "[  1.234] sent left #3: def nesy_left_3(): …" (the script's first line only).
[[nodiscard]] std::string format_log_entry(const DispatchLogEntry& entry);

// The last thing an arm's RTDE stream said.
struct ArmObservation {
  bool observed = false;   // a state ever arrived
  bool connected = false;  // the link was up when the dispatch ended
  rtde::RobotState state;
  DispatchClock::time_point time;  // when that state arrived
};

struct StepTiming {
  int step = -1;
  double sent = 0, confirmed = 0;  // seconds since the dispatch began; confirmed < 0 when it was not
  double timeout = 0;              // its allowance, s
};

struct DispatchResult {
  bool ok = false;
  std::string code;  // "" or kDispatchFaultCode
  DispatchFault fault = DispatchFault::None;
  std::string message;
  // Where it failed: the step of the dispatch order and the segment or gripper event it is
  // (-1 when the fault belongs to no step, e.g. the gate's connection check).
  int failed_step = -1, failed_segment = -1, failed_gripper = -1;
  std::size_t steps_confirmed = 0, segments_confirmed = 0, gripper_confirmed = 0;
  std::map<std::string, ArmObservation> arms;  // by arm id
  std::vector<StepTiming> timings;
  DispatchClock::time_point started;
  double total_seconds = 0;
  // The fault: when it became observable (the state that showed it arrived, the link broke,
  // the deadline passed) and when the halt's stopj went out (both unset when none).
  std::optional<DispatchClock::time_point> fault_observed, halt_sent;
  std::vector<DispatchLogEntry> log;

  // The joints the arm was last seen at (nullopt when it never reported).
  [[nodiscard]] std::optional<robot::Joints> last_joints(const std::string& arm) const;
  // Every script sent to the arm, in order (the log's delivered Sent and Stop entries).
  [[nodiscard]] std::vector<std::string> scripts_sent(const std::string& arm) const;
};

}  // namespace nesy::exec
