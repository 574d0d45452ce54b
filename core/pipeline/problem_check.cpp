#include "pipeline/problem_check.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <algorithm>
#include <set>

#include "pddl/analysis.h"
#include "pddl/diagnostic_format.h"
#include "pddl/writer.h"
#include "world/goal.h"

namespace nesy::pipeline {
namespace {

constexpr const char* kPerceptionMismatch = "problem.semantic.perception-mismatch";
constexpr const char* kGoalMismatch = "problem.semantic.goal-mismatch";

// The :init atom a perception finding is about, for its location.
const pddl::Atom* init_atom(const pddl::Problem& problem, const std::string& text) {
  for (const pddl::Atom& a : problem.init)
    if (pddl::to_pddl(a) == text) return &a;
  return nullptr;
}

void check_perception(const pddl::Problem& problem, const perception::PerceivedAtoms& perceived,
                      pddl::Diagnostics& out) {
  const perception::PerceptionComparison cmp = perception::compare_with_init(perceived, problem.init);
  for (const perception::AtomDisagreement& d : cmp.missing) {
    const pddl::Atom* atom = init_atom(problem, d.atom);
    const std::string seen =
        d.evidence.empty() ? "the camera sees nothing that supports it" : "the camera disagrees: " + d.evidence;
    out.error(kPerceptionMismatch, kProblemFile, atom ? atom->origin.range : problem.origin.range,
              fmt::format(":init says {}, but {} (confidence {:.2f})", d.atom, seen, d.confidence),
              "state the scene as the camera sees it");
  }
  for (const perception::AtomDisagreement& d : cmp.extra) {
    out.error(kPerceptionMismatch, kProblemFile, problem.origin.range,
              fmt::format("the camera sees {} (confidence {:.2f}), which :init does not state", d.atom, d.confidence),
              fmt::format("add {} to :init", d.atom));
  }
}

void check_goal(const pddl::Problem& problem, const world::StructuredGoal& expected, pddl::Diagnostics& out) {
  std::set<std::string> wanted, written;
  for (const pddl::Atom& a : world::goal_atoms(expected)) wanted.insert(pddl::to_pddl(a));
  for (const pddl::Atom& a : goal_atoms_of(problem.goal)) written.insert(pddl::to_pddl(a));
  if (wanted == written) return;
  std::vector<std::string> missing, extra;
  std::set_difference(wanted.begin(), wanted.end(), written.begin(), written.end(), std::back_inserter(missing));
  std::set_difference(written.begin(), written.end(), wanted.begin(), wanted.end(), std::back_inserter(extra));
  std::string message = "the :goal does not say what the operator asked for:";
  if (!extra.empty()) message += " it asks for " + fmt::format("{}", fmt::join(extra, " "));
  if (!missing.empty())
    message +=
        std::string(extra.empty() ? "" : ";") + " the request needs " + fmt::format("{}", fmt::join(missing, " "));
  out.error(kGoalMismatch, kProblemFile, problem.goal.origin.range, message,
            "read the goal again: which block goes where, bottom to top");
}

}  // namespace

std::vector<pddl::Atom> goal_atoms_of(const pddl::Condition& goal) {
  std::vector<pddl::Atom> out;
  if (goal.kind == pddl::Condition::Kind::Atom) out.push_back(goal.atom);
  if (goal.kind == pddl::Condition::Kind::And)
    for (const pddl::Condition& c : goal.children)
      if (c.kind == pddl::Condition::Kind::Atom) out.push_back(c.atom);
  return out;
}

std::string failure_code_of(const std::string& code) {
  if (code.starts_with("pddl.syntax.") || code.starts_with("pddl.input.") || code == "pddl.unsupported" ||
      code == "pddl.too-many-diagnostics")
    return "problem.syntax";
  if (code == "pddl.check.invariant") return "problem.semantic.invariant";
  if (code == "pddl.check.goal-unreachable") return "problem.semantic.unreachable";
  if (code.starts_with("problem.")) return code;  // ours, already in the taxonomy
  return "problem.semantic.unknown-name";
}

session::Diagnostic to_session(const pddl::Diagnostic& d) {
  session::Diagnostic s;
  s.severity = std::string(pddl::to_string(d.severity));
  s.code = d.code;
  s.line = static_cast<int>(d.range.begin.line);
  s.column = static_cast<int>(d.range.begin.column);
  s.end_line = static_cast<int>(d.range.end.line);
  s.end_column = static_cast<int>(d.range.end.column);
  s.message = d.message;
  s.hint = d.hint;
  return s;
}

ProblemCheck check_problem(const ProblemCheckInput& in) {
  ProblemCheck out;
  const pddl::SourceText problem{kProblemFile, in.problem_text};
  pddl::Analysis analysis = pddl::analyze(*in.domain, &problem);
  pddl::Diagnostics found = analysis.diagnostics;
  out.domain = std::move(analysis.domain);
  if (!found.has_errors() && analysis.problem) {
    if (in.perceived) check_perception(*analysis.problem, *in.perceived, found);
    if (in.expected_goal) check_goal(*analysis.problem, *in.expected_goal, found);
  }
  if (analysis.problem && !analysis.diagnostics.has_errors()) out.problem = std::move(analysis.problem);

  const pddl::Diagnostic* first = nullptr;
  bool syntax = false;
  for (const pddl::Diagnostic& d : found.items()) {
    out.diagnostics.push_back(to_session(d));
    if (d.severity != pddl::Severity::Error) continue;
    if (first == nullptr) first = &d;
    syntax = syntax || failure_code_of(d.code) == "problem.syntax";
    out.feedback += pddl::format_diagnostic(
        d, d.file == kProblemFile ? std::string_view(in.problem_text) : std::string_view(in.domain->text));
  }
  if (first != nullptr) {
    // A syntax error anywhere makes the file unreadable, whatever was reported first.
    out.failure = syntax ? "problem.syntax" : failure_code_of(first->code);
    out.message =
        fmt::format("{}:{}:{}: {}", first->file, first->range.begin.line, first->range.begin.column, first->message);
  }
  return out;
}

}  // namespace nesy::pipeline
