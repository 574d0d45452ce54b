// `nesyplan bench planner DIR`: every problem of a benchmark folder, each solved in its own
// process (`nesyplan plan ... --json`) so that peak RSS is per instance and a crash or an
// OS kill is one row, not the end of the run. Plans are validated; figures are compared
// with the folder's reference.csv (Fast Downward) when there is one.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bench_planner.h"
#include "platform/subprocess.h"

namespace nesy::cli {
namespace {

namespace fs = std::filesystem;

struct BenchOptions {
  std::string dir;
  std::string search = "astar";
  std::string heuristic = "lmcut";
  double time_limit = 60;
  double memory_limit_mb = 4096;
  std::string out;
};

using Reference = std::map<std::string, std::map<std::string, std::string>>;  // instance → column → value

Reference read_reference(const fs::path& csv) {
  Reference ref;
  std::ifstream in(csv);
  std::string line;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (header.empty()) {
      header = cells;
      continue;
    }
    for (std::size_t i = 1; i < cells.size() && i < header.size(); ++i) ref[cells[0]][header[i]] = cells[i];
  }
  return ref;
}

std::string cell(const Reference& ref, const std::string& instance, const std::string& column) {
  const auto row = ref.find(instance);
  if (row == ref.end()) return {};
  const auto c = row->second.find(column);
  return c == row->second.end() ? std::string() : c->second;
}

int run_bench(const BenchOptions& o) {
  const fs::path dir(o.dir);
  const fs::path domain = dir / "domain.pddl";
  if (!fs::is_regular_file(domain)) {
    std::cerr << "nesyplan bench planner: " << domain.string() << " not found\n";
    return kExitErrors;
  }
  std::vector<fs::path> problems;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".pddl" && e.path().filename() != "domain.pddl") problems.push_back(e.path());
  }
  std::sort(problems.begin(), problems.end());
  const Reference ref = read_reference(dir / "reference.csv");
  const bool optimal =
      o.search == "astar" && (o.heuristic == "lmcut" || o.heuristic == "hmax" || o.heuristic == "blind");

  std::ostringstream csv;
  csv << "instance,status,cost,expanded,generated,search_time_s,search_cpu_s,total_time_s,process_s,process_cpu_s,peak_"
         "rss_kb,valid,"
         "reference_optimal_cost,fd_lmcut_expansions,fd_lmcut_search_s\n";
  int solved = 0, valid = 0, cost_matches = 0, cost_compared = 0, fd_solved = 0, fd_solved_by_us = 0;
  int within_expansions = 0, within_time = 0;
  double total_search = 0, max_process = 0, max_process_cpu = 0;
  const std::string self = platform::self_executable();
  std::cout << std::left << std::setw(22) << "instance" << std::setw(11) << "status" << std::setw(6) << "cost"
            << std::setw(11) << "expanded" << std::setw(10) << "CPU s" << std::setw(9) << "RSS MB"
            << "Fast Downward (lmcut)\n";
  for (const fs::path& p : problems) {
    const std::string instance = p.stem().string();
    platform::SubprocessOptions so;
    so.time_limit_seconds = o.time_limit + 30;  // the planner stops itself; this guards a hang
    const auto r = platform::run_subprocess(
        {self, "plan", domain.string(), p.string(), "--json", "--search", o.search, "--heuristic", o.heuristic,
         "--time-limit", std::to_string(o.time_limit), "--memory-limit", std::to_string(o.memory_limit_mb)},
        so);
    nlohmann::json j = nlohmann::json::parse(r.out, nullptr, false);
    std::string status = j.is_object() ? j.value("status", "error") : "error";
    if (r.signal != 0) status = "killed";
    const std::int64_t cost = j.is_object() ? j.value("cost", std::int64_t{0}) : 0;
    const std::uint64_t expanded = j.is_object() ? j.value("expanded", std::uint64_t{0}) : 0;
    const double search_s = j.is_object() ? j.value("search_time_s", 0.0) : 0;
    // Fast Downward's "Search time" is CPU time: compare like with like.
    const double search_cpu_s = j.is_object() ? j.value("search_cpu_s", search_s) : 0;
    const double total_s = j.is_object() ? j.value("total_time_s", 0.0) : 0;
    max_process = std::max(max_process, r.seconds);  // the whole `nesyplan plan` process: start, parse, plan
    max_process_cpu = std::max(max_process_cpu, r.cpu_seconds);
    bool plan_valid = false;
    if (status == "solved") {
      ++solved;
      total_search += search_s;
      // Validate with the PDDL toolchain, in another process, from the written plan.
      const fs::path plan_file = fs::temp_directory_path() / ("nesyplan-bench-" + instance + ".plan");
      {
        std::ofstream pf(plan_file);
        for (const auto& step : j["plan"]) pf << step.get<std::string>() << "\n";
      }
      const auto v = platform::run_subprocess({self, "validate", domain.string(), p.string(), plan_file.string()});
      plan_valid = v.exit_code == 0;
      fs::remove(plan_file);
      if (plan_valid) ++valid;
    }
    const std::string ref_cost = cell(ref, instance, "optimal_cost");
    const std::string fd_solved_cell = cell(ref, instance, "fd_lmcut_solved");
    const std::string fd_exp = cell(ref, instance, "fd_lmcut_expansions");
    const std::string fd_search = cell(ref, instance, "fd_lmcut_search_s");
    if (optimal && status == "solved" && !ref_cost.empty()) {
      ++cost_compared;
      if (std::to_string(cost) == ref_cost) ++cost_matches;
    }
    if (fd_solved_cell == "yes") {
      ++fd_solved;
      if (status == "solved") {
        ++fd_solved_by_us;
        if (!fd_exp.empty() && static_cast<double>(expanded) <= 1.2 * std::stod(fd_exp)) ++within_expansions;
        if (!fd_search.empty() && search_cpu_s <= std::max(std::stod(fd_search), 0.001)) ++within_time;
      }
    }
    csv << instance << "," << status << "," << cost << "," << expanded << ","
        << (j.is_object() ? j.value("generated", 0) : 0) << "," << search_s << "," << search_cpu_s << "," << total_s
        << "," << r.seconds << "," << r.cpu_seconds << "," << r.max_rss_kb << "," << (plan_valid ? "yes" : "no") << ","
        << ref_cost << "," << fd_exp << "," << fd_search << "\n";
    std::cout << std::left << std::setw(22) << instance << std::setw(11) << status << std::setw(6)
              << (status == "solved" ? std::to_string(cost) : "-") << std::setw(11) << expanded << std::setw(10)
              << std::fixed << std::setprecision(3) << search_cpu_s << std::setw(9) << std::setprecision(1)
              << r.max_rss_kb / 1024.0
              << (fd_solved_cell == "yes" ? fd_exp + " exp, " + fd_search + " s" : fd_solved_cell)
              << (status == "solved" && !plan_valid ? "  PLAN INVALID" : "") << "\n"
              << std::flush;
  }
  std::cout << "\n"
            << solved << "/" << problems.size() << " solved (" << o.search << ", " << o.heuristic << ", "
            << o.time_limit << " s each), " << valid << " plans valid, total search " << std::setprecision(2)
            << total_search << " s; slowest whole process " << std::setprecision(3) << max_process << " s wall, "
            << max_process_cpu << " s CPU\n";
  if (cost_compared > 0) std::cout << cost_matches << "/" << cost_compared << " costs equal the reference optimum\n";
  if (fd_solved > 0) {
    std::cout << fd_solved_by_us << "/" << fd_solved << " of the instances Fast Downward solves; of those, "
              << within_expansions << " within 1.2x its expansions, " << within_time << " within its search time\n";
  }
  if (!o.out.empty()) {
    std::ofstream out(o.out);
    out << csv.str();
    if (!out) {
      std::cerr << "nesyplan bench planner: cannot write " << o.out << "\n";
      return kExitErrors;
    }
  }
  return valid == solved ? kExitOk : kExitErrors;
}

}  // namespace

std::function<int()> add_bench_planner_command(CLI::App& bench) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* sub = bench.add_subcommand("planner", "Solve every problem of a benchmark folder; CSV and summary");
  sub->add_option("DIR", o->dir, "folder with domain.pddl, problems, optional reference.csv")->required();
  sub->add_option("--search", o->search)->capture_default_str();
  sub->add_option("--heuristic", o->heuristic)->capture_default_str();
  sub->add_option("--time-limit", o->time_limit, "seconds per instance")->capture_default_str();
  sub->add_option("--memory-limit", o->memory_limit_mb, "MiB per instance")->capture_default_str();
  sub->add_option("--out", o->out, "CSV file");
  return [o, sub] { return sub->parsed() ? run_bench(*o) : -1; };
}

}  // namespace nesy::cli
