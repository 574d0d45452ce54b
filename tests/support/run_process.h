#pragma once

// The CLI under test, run through core's subprocess runner (exit code, output, peak RSS).

#include <string>
#include <vector>

#include "platform/subprocess.h"

namespace nesy::test {

struct ProcessResult {
  int exit_code = -1;
  int signal = 0;
  std::string out;
  std::string err;
  long max_rss_kb = 0;
  bool hung = false;  // still running after the guard time, then killed
};

inline std::string cli_path() {
  return NESY_CLI_PATH;
}

// `guard_seconds` is a hang guard, not a speed target: far above any expected run time.
inline ProcessResult run_process(const std::vector<std::string>& args, int guard_seconds = 300) {
  platform::SubprocessOptions options;
  options.time_limit_seconds = guard_seconds;
  const platform::SubprocessResult r = platform::run_subprocess(args, options);
  return ProcessResult{r.exit_code, r.signal, r.out, r.err, r.max_rss_kb, r.timed_out};
}

// What went wrong with a process, for failure messages: its end, stderr's tail, stdout's head.
inline std::string describe_process(const ProcessResult& r) {
  return "exit " + std::to_string(r.exit_code) + ", signal " + std::to_string(r.signal) + (r.hung ? ", hung" : "") +
         "\n--- stderr (tail) ---\n" + r.err.substr(r.err.size() > 3000 ? r.err.size() - 3000 : 0) +
         "\n--- stdout (head) ---\n" + r.out.substr(0, 3000);
}

}  // namespace nesy::test
