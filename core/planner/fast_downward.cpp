#include "planner/fast_downward.h"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "pddl/writer.h"
#include "platform/subprocess.h"

namespace nesy::planner {
namespace {

namespace fs = std::filesystem;

constexpr const char* kNotInstalled =
    "Fast Downward is not installed: fast-downward.py was not found on PATH (set --fd-path)";

bool is_executable_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

std::optional<std::string> find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;  // an empty entry would mean the working directory: not ours to search
    const fs::path candidate = fs::path(dir) / name;
    if (is_executable_file(candidate)) return candidate.string();
  }
  return std::nullopt;
}

// A folder from mkdtemp, removed with everything in it when this goes out of scope.
class PrivateFolder {
 public:
  PrivateFolder() {
    std::error_code ec;
    fs::path base = fs::temp_directory_path(ec);
    if (ec) base = "/tmp";
    std::string pattern = (base / "nesyplan-fd-XXXXXX").string();
    if (::mkdtemp(pattern.data()) != nullptr) {
      path_ = pattern;
    } else {
      error_ = "cannot create a temporary folder in " + base.string() + ": " + std::strerror(errno);
    }
  }
  ~PrivateFolder() {
    if (path_.empty()) return;
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  PrivateFolder(const PrivateFolder&) = delete;
  PrivateFolder& operator=(const PrivateFolder&) = delete;

  [[nodiscard]] bool ok() const { return !path_.empty(); }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] const std::string& error() const { return error_; }

 private:
  std::string path_;
  std::string error_;
};

bool write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
  return static_cast<bool>(out);
}

std::optional<std::string> read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

struct ParsedPlan {
  std::vector<std::string> steps;
  Cost cost = 0;
};

// Fast Downward's plan file: one "(action args)" a line, then "; cost = N (unit cost)".
// Anything else (or no cost line: a file cut short) is not a plan.
std::optional<ParsedPlan> parse_plan_file(const std::string& text) {
  static const std::regex cost_line(R"(^;\s*cost\s*=\s*(\d+))");
  ParsedPlan plan;
  bool has_cost = false;
  std::stringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    line = trim(line);
    if (line.empty()) continue;
    if (line.front() == ';') {
      std::smatch m;
      if (std::regex_search(line, m, cost_line)) {
        plan.cost = std::stoll(m[1].str());
        has_cost = true;
      }
      continue;
    }
    if (line.front() != '(' || line.back() != ')' || line.size() < 3) return std::nullopt;
    plan.steps.push_back(line);
  }
  if (!has_cost) return std::nullopt;
  return plan;
}

// The plan Fast Downward left in `folder`: sas_plan, or for anytime aliases the cheapest of
// sas_plan.1, sas_plan.2, ... (the later one on equal cost). `found` tells whether any plan
// file was there at all, parseable or not.
std::optional<ParsedPlan> read_best_plan(const fs::path& folder, bool& found, std::string& unreadable) {
  found = false;
  std::optional<ParsedPlan> best;
  int best_index = -1;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(folder, ec)) {
    const std::string name = e.path().filename().string();
    int index = 0;
    if (name == "sas_plan") {
      index = 0;
    } else if (name.rfind("sas_plan.", 0) == 0 && name.size() > 9 &&
               name.find_first_not_of("0123456789", 9) == std::string::npos) {
      index = std::atoi(name.c_str() + 9);
    } else {
      continue;
    }
    found = true;
    const auto text = read_text(e.path());
    const auto plan = text ? parse_plan_file(*text) : std::nullopt;
    if (!plan) {
      unreadable = name;
      continue;
    }
    if (!best || plan->cost < best->cost || (plan->cost == best->cost && index > best_index)) {
      best = plan;
      best_index = index;
    }
  }
  return best;
}

// "Expanded 12 state(s).", summed over a portfolio's components.
void parse_statistics(const std::string& log, SearchStatistics& stats) {
  static const std::regex expanded(R"(Expanded (\d+) state\(s\)\.)");
  static const std::regex generated(R"(Generated (\d+) state\(s\)\.)");
  static const std::regex evaluated(R"(Evaluated (\d+) state\(s\)\.)");
  static const std::regex search_time(R"(Search time: ([0-9]+(?:\.[0-9]+)?)s)");
  std::stringstream lines(log);
  std::string line;
  while (std::getline(lines, line)) {
    std::smatch m;
    if (std::regex_search(line, m, expanded)) stats.expanded += std::stoull(m[1].str());
    if (std::regex_search(line, m, generated)) stats.generated += std::stoull(m[1].str());
    if (std::regex_search(line, m, evaluated)) stats.evaluated += std::stoull(m[1].str());
    if (std::regex_search(line, m, search_time)) stats.search_seconds += std::stod(m[1].str());
  }
}

// The last lines of a log, for an error message.
std::string tail(const std::string& text, std::size_t max_lines = 15, std::size_t max_chars = 1500) {
  std::vector<std::string> lines;
  std::stringstream in(trim(text));
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  std::string t;
  for (std::size_t i = lines.size() > max_lines ? lines.size() - max_lines : 0; i < lines.size(); ++i) {
    t += lines[i] + (i + 1 < lines.size() ? "\n" : "");
  }
  if (t.size() > max_chars) t = "..." + t.substr(t.size() - max_chars);
  return t;
}

std::string seconds_text(double s) {
  std::ostringstream o;
  o << s;
  return o.str();
}

SearchResult run_in_folder(const PrivateFolder& folder, const std::string& executable,
                           const FastDownwardOptions& options) {
  SearchResult result;
  result.planner = "fast-downward --alias " + options.alias;

  std::vector<std::string> argv{executable, "--alias", options.alias};
  double fd_time_limit = 0;
  if (options.time_limit_seconds > 0) {
    fd_time_limit = std::max(1.0, std::ceil(options.time_limit_seconds));
    argv.push_back("--overall-time-limit");
    argv.push_back(std::to_string(static_cast<long long>(fd_time_limit)) + "s");
  }
  if (options.memory_limit_bytes > 0) {
    const std::size_t mib = std::max<std::size_t>(1, (options.memory_limit_bytes + (1u << 20) - 1) >> 20);
    argv.push_back("--overall-memory-limit");
    argv.push_back(std::to_string(mib) + "M");
  }
  argv.push_back("domain.pddl");
  argv.push_back("problem.pddl");

  platform::SubprocessOptions run;
  run.working_directory = folder.path();
  run.cancel = options.cancel;
  if (fd_time_limit > 0) run.time_limit_seconds = fd_time_limit + std::max(0.0, options.kill_grace_seconds);
  const platform::SubprocessResult r = platform::run_subprocess(argv, run);

  result.stats.peak_memory_bytes = static_cast<std::size_t>(r.max_rss_kb) * 1024;
  if (!r.started) {
    result.explanation = "cannot run Fast Downward (" + executable + "): " + r.error;
    return result;
  }
  parse_statistics(r.out, result.stats);
  if (result.stats.search_seconds == 0) result.stats.search_seconds = r.seconds;

  if (r.cancelled) {
    result.status = SearchStatus::Limit;
    result.limit = LimitKind::Cancelled;
    result.explanation = "cancelled: Fast Downward's process group was killed";
    return result;
  }
  if (r.timed_out) {
    result.status = SearchStatus::Limit;
    result.limit = LimitKind::Time;
    result.explanation = "Fast Downward did not stop within its time limit of " + seconds_text(fd_time_limit) +
                         " s; its process group was killed";
    return result;
  }
  if (r.signal != 0) {
    result.explanation =
        "Fast Downward was killed by signal " + std::to_string(r.signal) + " (" + strsignal(r.signal) + ")";
    const std::string err = tail(r.err);
    if (!err.empty()) result.explanation += ":\n" + err;
    return result;
  }

  const int code = r.exit_code;
  const auto failed = [&](const std::string& what) {
    result.status = SearchStatus::Error;
    result.explanation = what + " (Fast Downward exit code " + std::to_string(code) + ", " + fd_exit_name(code) + ")";
    const std::string log = tail(r.err.empty() ? r.out : r.err);
    if (!log.empty()) result.explanation += ":\n" + log;
  };
  const auto limit = [&](LimitKind kind, const std::string& what) {
    result.status = SearchStatus::Limit;
    result.limit = kind;
    result.explanation = what + " (Fast Downward exit code " + std::to_string(code) + ", " + fd_exit_name(code) + ")";
  };

  switch (code) {
    case fd_exit::kSuccess:
    case fd_exit::kSearchPlanFoundAndOutOfMemory:
    case fd_exit::kSearchPlanFoundAndOutOfTime:
    case fd_exit::kSearchPlanFoundAndOutOfMemoryAndTime: {
      bool found = false;
      std::string unreadable;
      const auto plan = read_best_plan(folder.path(), found, unreadable);
      if (plan) {
        result.status = SearchStatus::Solved;
        result.plan = plan->steps;
        result.cost = plan->cost;
        return result;
      }
      if (code == fd_exit::kSearchPlanFoundAndOutOfMemory) {
        limit(LimitKind::Memory, "Fast Downward ran out of memory");
      } else if (code != fd_exit::kSuccess) {
        limit(LimitKind::Time, "Fast Downward ran out of time");
      }
      if (code != fd_exit::kSuccess && !found) return result;
      failed(found ? "Fast Downward's plan file " + unreadable + " is not a plan"
                   : std::string("Fast Downward reported success but wrote no plan file"));
      return result;
    }
    case fd_exit::kTranslateUnsolvable:
      result.status = SearchStatus::Unsolvable;
      result.explanation = "Fast Downward's translator proved the task unsolvable (a goal is unreachable)";
      return result;
    case fd_exit::kSearchUnsolvable:
      result.status = SearchStatus::Unsolvable;
      result.explanation = "Fast Downward's search exhausted the reachable states: the task is unsolvable";
      return result;
    case fd_exit::kSearchUnsolvedIncomplete:
      failed("Fast Downward's incomplete search found no plan; this does not prove the task unsolvable");
      return result;
    case fd_exit::kTranslateOutOfMemory:
    case fd_exit::kSearchOutOfMemory:
      limit(LimitKind::Memory, "Fast Downward ran out of memory");
      return result;
    case fd_exit::kTranslateOutOfTime:
    case fd_exit::kSearchOutOfTime:
      limit(LimitKind::Time, "Fast Downward ran out of time");
      return result;
    case fd_exit::kSearchOutOfMemoryAndTime:
      limit(LimitKind::Time, "Fast Downward ran out of time and memory");
      return result;
    case fd_exit::kDriverInputError:
      failed(options.time_limit_seconds <= 0
                 ? "Fast Downward refused its arguments; portfolio aliases such as seq-opt-fdss-1 need a time "
                   "limit (--time-limit)"
                 : std::string("Fast Downward refused its arguments"));
      return result;
    default:
      failed("Fast Downward failed");
      return result;
  }
}

SearchResult not_installed(const FastDownwardOptions& options) {
  SearchResult result;
  result.status = SearchStatus::Error;
  result.planner = "fast-downward --alias " + options.alias;
  result.explanation = options.path.empty() ? std::string(kNotInstalled)
                                            : "Fast Downward was not found: " + options.path +
                                                  " is not an executable fast-downward.py (check --fd-path)";
  return result;
}

SearchResult run_with_texts(const std::string& domain_text, const std::string& problem_text,
                            const FastDownwardOptions& options) {
  const auto executable = find_fast_downward(options.path);
  if (!executable) return not_installed(options);
  const PrivateFolder folder;
  if (!folder.ok()) {
    SearchResult result;
    result.planner = "fast-downward --alias " + options.alias;
    result.explanation = folder.error();
    return result;
  }
  const fs::path dir(folder.path());
  if (!write_text(dir / "domain.pddl", domain_text) || !write_text(dir / "problem.pddl", problem_text)) {
    SearchResult result;
    result.planner = "fast-downward --alias " + options.alias;
    result.explanation = "cannot write the task into " + folder.path();
    return result;
  }
  return run_in_folder(folder, *executable, options);
}

}  // namespace

const char* fd_exit_name(int code) {
  switch (code) {
    case fd_exit::kSuccess:
      return "success";
    case fd_exit::kSearchPlanFoundAndOutOfMemory:
      return "search-plan-found-and-out-of-memory";
    case fd_exit::kSearchPlanFoundAndOutOfTime:
      return "search-plan-found-and-out-of-time";
    case fd_exit::kSearchPlanFoundAndOutOfMemoryAndTime:
      return "search-plan-found-and-out-of-memory-and-time";
    case fd_exit::kTranslateUnsolvable:
      return "translate-unsolvable";
    case fd_exit::kSearchUnsolvable:
      return "search-unsolvable";
    case fd_exit::kSearchUnsolvedIncomplete:
      return "search-unsolved-incomplete";
    case fd_exit::kTranslateOutOfMemory:
      return "translate-out-of-memory";
    case fd_exit::kTranslateOutOfTime:
      return "translate-out-of-time";
    case fd_exit::kSearchOutOfMemory:
      return "search-out-of-memory";
    case fd_exit::kSearchOutOfTime:
      return "search-out-of-time";
    case fd_exit::kSearchOutOfMemoryAndTime:
      return "search-out-of-memory-and-time";
    case fd_exit::kTranslateCriticalError:
      return "translate-critical-error";
    case fd_exit::kTranslateInputError:
      return "translate-input-error";
    case fd_exit::kSearchCriticalError:
      return "search-critical-error";
    case fd_exit::kSearchInputError:
      return "search-input-error";
    case fd_exit::kSearchUnsupported:
      return "search-unsupported";
    case fd_exit::kDriverCriticalError:
      return "driver-critical-error";
    case fd_exit::kDriverInputError:
      return "driver-input-error";
    case fd_exit::kDriverUnsupported:
      return "driver-unsupported";
    default:
      return "unknown";
  }
}

std::optional<std::string> find_fast_downward(const std::string& path_option) {
  if (path_option.empty()) {
    if (auto p = find_on_path("fast-downward.py")) return p;
    return find_on_path("fast-downward");
  }
  if (path_option.find('/') == std::string::npos) return find_on_path(path_option);
  const fs::path p(path_option);
  std::error_code ec;
  if (fs::is_directory(p, ec)) {  // a Fast Downward checkout
    if (is_executable_file(p / "fast-downward.py")) return (p / "fast-downward.py").string();
    return std::nullopt;
  }
  if (is_executable_file(p)) return p.string();
  return std::nullopt;
}

SearchResult run_fast_downward(const pddl::Domain& domain, const pddl::Problem& problem,
                               const FastDownwardOptions& options) {
  return run_with_texts(pddl::write_domain(domain), pddl::write_problem(problem), options);
}

SearchResult run_fast_downward_files(const std::string& domain_path, const std::string& problem_path,
                                     const FastDownwardOptions& options) {
  const auto domain_text = read_text(domain_path);
  const auto problem_text = read_text(problem_path);
  if (!domain_text || !problem_text) {
    SearchResult result;
    result.planner = "fast-downward --alias " + options.alias;
    result.explanation = "cannot read " + (domain_text ? problem_path : domain_path);
    return result;
  }
  return run_with_texts(*domain_text, *problem_text, options);
}

}  // namespace nesy::planner
