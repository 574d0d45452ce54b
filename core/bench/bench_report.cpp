#include "bench/bench_report.h"

#include <fmt/format.h>

#include <array>
#include <exception>
#include <filesystem>
#include <optional>
#include <set>
#include <string_view>
#include <utility>
#include <vector>

#include "bench/bench_tally.h"
#include "llm/fault.h"
#include "platform/atomic_write.h"
#include "platform/png_encoder.h"

namespace nesy::pipeline {

namespace {

bool in_family(std::string_view code, std::string_view family) {
  return code.starts_with(family) && (code.size() == family.size() || code[family.size()] == '.');
}

std::string percent(double fraction) {
  return fmt::format("{:.1f} %", 100 * fraction);
}

// "7 (87.5 %)"; "0 (—)" when there is nothing to take a share of.
std::string count_share(int count, int of) {
  return of == 0 ? fmt::format("{} (—)", count) : fmt::format("{} ({})", count, percent(double(count) / of));
}

// "22 of 30 runs (73.3 %)".
std::string of_runs(int count, int runs) {
  return runs == 0 ? "no runs" : fmt::format("{} of {} runs ({})", count, runs, percent(double(count) / runs));
}

// Table 1's cells, the share first as in the paper: "73.3 % (22)".
std::string share_count(int count, int of) {
  return of == 0 ? fmt::format("— ({})", count) : fmt::format("{} ({})", percent(double(count) / of), count);
}

// ---- CSV ----

std::string csv_field(std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';  // RFC 4180: a quote inside a quoted field is doubled
    out += c;
  }
  return out + '"';
}

void append_csv_rows(std::string& out, std::string_view mode, const std::vector<BenchRun>& runs) {
  for (const BenchRun& run : runs) {
    std::string failures, faults;
    for (std::size_t i = 0; i < run.attempts.size(); ++i) {
      const BenchAttempt& a = run.attempts[i];
      if (i > 0) failures += ';';
      failures += a.failure.empty() ? "-" : a.failure;
      if (a.injected_fault.empty()) continue;
      if (!faults.empty()) faults += ';';
      faults += a.injected_fault;
    }
    const std::array<std::string, 12> fields = {std::string(mode),
                                                std::to_string(run.problem),
                                                std::to_string(run.seed),
                                                std::to_string(run.attempts.size()),
                                                failures,
                                                faults,
                                                run.outcome,
                                                run.failure,
                                                std::string(kColumns[column_of(run)]),
                                                std::to_string(run.tokens),
                                                fmt::format("{:.4f}", run.seconds),
                                                std::to_string(run.replans)};
    for (std::size_t i = 0; i < fields.size(); ++i) out += (i ? "," : "") + csv_field(fields[i]);
    out += '\n';
  }
}

// ---- Markdown ----

// Table cells must not contain a bare '|' (a replay:FILE path might).
std::string md(std::string_view text) {
  std::string out;
  for (const char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

// The paper's Table 2 (GPT-4-Turbo, 30 problems per domain): success without and with
// replanning. It gives no pick-and-place figure.
struct PaperSuccess {
  std::string_view domain;
  double without, with;
};
constexpr std::array<PaperSuccess, 2> kPaper = {{{"stack", 73.3, 96.7}, {"rearrange", 93.3, 100.0}}};

std::string paper_figures(const std::string& domain) {
  for (const PaperSuccess& p : kPaper) {
    if (p.domain == domain) return fmt::format("{:.1f} % → {:.1f} %", p.without, p.with);
  }
  return "—";
}

void append_table1(std::string& out, const ReplanBenchResult& r, const Tally& without, const Tally& with) {
  const bool other = without.counts[kOther] + with.counts[kOther] > 0;
  // The paper's column order, success last.
  std::vector<std::size_t> columns = {1, 2, 3};
  if (other) columns.push_back(kOther);
  columns.push_back(kSuccess);
  out += "## Outcomes (the paper's Table 1)\n\n|";
  std::string rule = "|---|";
  for (const std::size_t c : columns) {
    out += fmt::format(" | {}", kColumnTitles[c]);
    rule += "---:|";
  }
  out += " |\n" + rule + "\n";
  const auto row = [&](const std::string& label, const Tally& t) {
    out += "| " + label;
    for (const std::size_t c : columns) out += " | " + share_count(t.counts[c], t.runs);
    out += " |\n";
  };
  row("without replanning", without);
  row(fmt::format("with replanning (≤ {})", r.max_replans), with);
  out += fmt::format(
      "\nShare of the runs of each mode (one per problem), with counts. \"Syntax\" is the paper's sense: the "
      "planner rejects the file (problem.syntax, problem.semantic.unknown-name); \"semantic\": other problem.* "
      "codes and planner.limit; \"program\": code.*, motion.*, exec.*{}.\n\n",
      other ? "; \"other\": anything else (llm.*)" : "");
}

void append_table2(std::string& out, const ReplanBenchResult& r, const Tally& without, const Tally& with) {
  const std::string paper = paper_figures(r.domain);
  out += "## Success by domain (the paper's Table 2)\n\n";
  out += "| domain | ours: without → with | paper: without → with |\n|---|---|---|\n";
  out += fmt::format("| {} | {} → {} | {} |\n\n", md(domain_title(r.domain)), percent(without.share(kSuccess)),
                     percent(with.share(kSuccess)), paper);
  out += "The paper's figures are GPT-4-Turbo's, over 30 problems per domain";
  out += paper == "—" ? "; it gives none for this domain.\n\n" : ".\n\n";
}

void append_faults(std::string& out, const ReplanBenchResult& r, const Tally& without, const Tally& with) {
  out += "## Fault accounting\n\n";
  if (!r.simulated && without.injected + with.injected == 0) {
    out += "No faults recorded: only the simulated LLM reports the faults in its answers.\n\n";
    return;
  }
  const Tally both = without + with;
  out += "| | without replanning | with replanning | both |\n|---|---:|---:|---:|\n";
  const auto row = [&](std::string_view label, int Tally::*count, int Tally::*of) {
    out += fmt::format("| {} | ", label);
    for (const Tally* t : {&without, &with, &both}) {
      out += (of ? count_share(t->*count, t->*of) : std::to_string(t->*count)) + (t == &both ? " |\n" : " | ");
    }
  };
  row("faults injected", &Tally::injected, nullptr);
  row("caught before dispatch (% of injected)", &Tally::caught, &Tally::injected);
  row("escaped to execution (% of injected)", &Tally::escaped, &Tally::injected);
  row("classified correctly (% of caught)", &Tally::classified, &Tally::caught);
  out +=
      "\nA fault is caught when a check after its answer fails before dispatch, and escapes when the answer "
      "carrying it reaches execution; classified correctly: caught with the code `llm::expected_failure` gives "
      "its kind.\n\n";
}

void append_confusion(std::string& out, const ReplanBenchResult& r) {
  if (r.confusion.empty()) return;
  std::set<std::string> detected;
  for (const auto& [kind, codes] : r.confusion) {
    for (const auto& [code, n] : codes) detected.insert(code);
  }
  // "" (never detected) goes last, after the codes.
  std::vector<std::string> columns;
  for (const std::string& code : detected) {
    if (!code.empty()) columns.push_back(code);
  }
  if (detected.contains("")) columns.emplace_back();
  out += "## Injected fault → detected code\n\n| injected fault";
  std::string rule = "|---|";
  for (const std::string& code : columns) {
    out += " | " + (code.empty() ? std::string("not detected") : md(code));
    rule += "---:|";
  }
  out += " |\n" + rule + "\n";
  for (const auto& [kind, codes] : r.confusion) {
    const std::optional<llm::FaultKind> known = llm::parse_fault_kind(kind);
    out += "| " + md(kind);
    for (const std::string& code : columns) {
      const auto it = codes.find(code);
      const int n = it == codes.end() ? 0 : it->second;
      const bool expected = known && llm::expected_failure(*known) == code;
      out += expected && n > 0 ? fmt::format(" | **{}**", n) : fmt::format(" | {}", n);
    }
    out += " |\n";
  }
  out += "\nAttempts of both modes. Bold: the code `llm::expected_failure` gives the kind.\n\n";
}

void append_cost(std::string& out, const ReplanBenchResult& r, const Tally& without, const Tally& with) {
  out += "## Cost\n\n";
  out += "| | mean tokens / problem | mean seconds / problem | mean replans / problem | goal reached | wall time |\n";
  out += "|---|---:|---:|---:|---:|---:|\n";
  const auto row = [&](const std::string& label, const Tally& t) {
    out += fmt::format("| {} | {:.0f} | {:.3f} s | {:.2f} | {} | {:.2f} s |\n", label, t.mean(t.tokens),
                       t.mean(t.seconds), t.mean(t.replans), count_share(t.goal_reached, t.runs), t.wall);
  };
  row("without replanning", without);
  row(fmt::format("with replanning (≤ {})", r.max_replans), with);
  out +=
      fmt::format("\nFirst answers clean (without replanning): {}. Repaired within the limit (with replanning): {}.\n",
                  of_runs(without.first_clean, without.runs), of_runs(with.repaired, with.runs));
}

}  // namespace

std::string table_column(const std::string& failure_code) {
  if (failure_code.empty()) return "success";
  if (in_family(failure_code, "problem.syntax") || in_family(failure_code, "problem.semantic.unknown-name")) {
    return "syntax";
  }
  if (in_family(failure_code, "problem") || in_family(failure_code, "planner.limit")) return "semantic";
  for (const std::string_view family : {"code", "motion", "exec"}) {
    if (in_family(failure_code, family)) return "program";
  }
  return "other";
}

std::string results_csv(const ReplanBenchResult& result) {
  std::string out =
      "mode,problem,seed,attempts,failures,injected_faults,outcome,failure,column,tokens,seconds,replans\n";
  append_csv_rows(out, "no-replan", result.without_replanning);
  append_csv_rows(out, "replan", result.with_replanning);
  return out;
}

std::string summary_markdown(const ReplanBenchResult& r) {
  const Tally without = tally(r.without_replanning, r.seconds_without);
  const Tally with = tally(r.with_replanning, r.seconds_with);
  std::string out = fmt::format("# Replanning benchmark: {}\n\n", md(domain_title(r.domain)));
  out += fmt::format(
      "{} problems (`{}`), seed {}, LLM `{}`{}, at most {} replans.\n\n", r.problems, md(r.domain), r.seed, md(r.llm),
      r.simulated ? " (simulated LLM: figures measure the pipeline's fault handling, not a model)" : "", r.max_replans);
  append_table1(out, r, without, with);
  append_table2(out, r, without, with);
  append_faults(out, r, without, with);
  append_confusion(out, r);
  append_cost(out, r, without, with);
  return out;
}

nlohmann::json bench_summary_json(const ReplanBenchResult& r) {
  const Tally without = tally(r.without_replanning, r.seconds_without);
  const Tally with = tally(r.with_replanning, r.seconds_with);
  const auto shares = [](const Tally& t) {
    nlohmann::json j = nlohmann::json::object();
    for (std::size_t c = 0; c < kColumns.size(); ++c) j[std::string(kColumns[c])] = t.share(c);
    return j;
  };
  const auto counts = [](const Tally& t) {
    nlohmann::json j = nlohmann::json::object();
    for (std::size_t c = 0; c < kColumns.size(); ++c) j[std::string(kColumns[c])] = t.counts[c];
    return j;
  };
  nlohmann::json confusion = nlohmann::json::object();
  for (const auto& [kind, codes] : r.confusion) {
    for (const auto& [code, n] : codes) confusion[kind][code] = n;
  }
  const Tally both = without + with;
  return {{"domain", r.domain},
          {"problems", r.problems},
          {"seed", r.seed},
          {"max_replans", r.max_replans},
          {"llm", r.llm},
          {"simulated", r.simulated},
          {"success_no_replan", without.share(kSuccess)},
          {"success_replan", with.share(kSuccess)},
          {"columns_no_replan", shares(without)},
          {"columns_replan", shares(with)},
          {"counts_no_replan", counts(without)},
          {"counts_replan", counts(with)},
          {"faults_injected", both.injected},
          {"faults_caught", both.caught},
          {"faults_escaped", both.escaped},
          {"classified_correctly", both.classified},
          {"seconds_no_replan", r.seconds_without},
          {"seconds_replan", r.seconds_with},
          {"mean_tokens_no_replan", without.mean(without.tokens)},
          {"mean_tokens_replan", with.mean(with.tokens)},
          {"mean_seconds_no_replan", without.mean(without.seconds)},
          {"mean_seconds_replan", with.mean(with.seconds)},
          {"confusion", confusion},
          {"first_answers_clean", without.first_clean},
          {"repaired_within_limit", with.repaired}};
}

std::string write_bench_report(const ReplanBenchResult& result, const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return fmt::format("{}: cannot create the directory: {}", dir, ec.message());
  if (!fs::is_directory(dir, ec)) return fmt::format("{}: not a directory", dir);
  const fs::path base(dir);
  const std::pair<const char*, std::string> texts[] = {{"results.csv", results_csv(result)},
                                                       {"summary.md", summary_markdown(result)}};
  for (const auto& [name, text] : texts) {
    if (std::string e = platform::write_file_atomically((base / name).string(), text); !e.empty()) return e;
  }
  // Encoded in memory and written like the others (rather than cv::imwrite): the same
  // atomic replacement, and an error that says why instead of imwrite's bare false.
  const std::string png_path = (base / "summary.png").string();
  const cv::Mat chart = summary_chart(result);
  const std::string png =
      platform::encode_png(chart.data, chart.cols, chart.rows, chart.step, platform::PixelOrder::Bgr);
  if (png.empty()) return png_path + ": cannot encode the chart as PNG";
  return platform::write_file_atomically(png_path, png);
}

}  // namespace nesy::pipeline
