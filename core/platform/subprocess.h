#pragma once

// Runs a program to completion in its own process group and reports its exit status,
// output and peak memory (ru_maxrss from wait4). A time limit kills the whole group, so
// a driver script's children (Fast Downward's translator and search) die with it.

#include <atomic>
#include <string>
#include <vector>

namespace nesy::platform {

struct SubprocessResult {
  bool started = false;  // false: the program could not be run (see `error`)
  int exit_code = -1;    // -1 when ended by a signal
  int signal = 0;
  bool timed_out = false;
  bool cancelled = false;
  std::string out;
  std::string err;
  long max_rss_kb = 0;
  double seconds = 0;      // wall clock
  double cpu_seconds = 0;  // user + system time of the child (wait4): steady under load
  std::string error;
};

struct SubprocessOptions {
  double time_limit_seconds = 0;  // 0: none
  const std::atomic<bool>* cancel = nullptr;
  std::string working_directory;  // empty: inherit
};

[[nodiscard]] SubprocessResult run_subprocess(const std::vector<std::string>& argv,
                                              const SubprocessOptions& options = {});

// The running executable's own path (/proc/self/exe), to re-run it for isolation.
[[nodiscard]] std::string self_executable();

}  // namespace nesy::platform
