#include <iostream>
#include <memory>

#include "commands.h"
#include "pddl/analysis.h"
#include "pddl/diagnostic_format.h"
#include "pddl/domain_index.h"
#include "pddl/invariants.h"

namespace nesy::cli {
namespace {

struct CheckOptions {
  std::string domain;
  std::string problem;
  bool json = false;
  bool invariants = false;
};

// The domain's state invariants, one per line: what the checker and the planner rely on.
void print_invariants(const pddl::Domain& domain) {
  const pddl::DomainIndex index(domain);
  for (const pddl::Invariant& inv : pddl::find_invariants(index)) {
    std::cout << "invariant: " << inv.text() << (inv.exactly_one ? " exactly one" : " at most one") << "\n";
  }
}

int run_check(const CheckOptions& o) {
  pddl::Diagnostics read_errors;
  const auto domain = pddl::read_source(o.domain, read_errors);
  std::optional<pddl::SourceText> problem;
  if (!o.problem.empty()) problem = pddl::read_source(o.problem, read_errors);

  pddl::Analysis analysis;
  if (domain && (o.problem.empty() || problem)) analysis = pddl::analyze(*domain, problem ? &*problem : nullptr);
  pddl::Diagnostics all = read_errors;
  all.append(analysis.diagnostics);

  if (o.invariants && analysis.domain && !all.has_errors()) print_invariants(*analysis.domain);
  if (o.json) {
    std::cout << pddl::diagnostics_to_json(all.items()) << "\n";
  } else {
    for (const pddl::Diagnostic& d : all.items()) {
      const std::string_view text = (domain && d.file == domain->path)     ? std::string_view(domain->text)
                                    : (problem && d.file == problem->path) ? std::string_view(problem->text)
                                                                           : std::string_view();
      std::cout << pddl::format_diagnostic(d, text);
    }
    if (!all.has_errors()) {
      std::cout << (o.problem.empty() ? o.domain : o.problem) << ": ok";
      if (all.warning_count() > 0) std::cout << " (" << all.warning_count() << " warnings)";
      std::cout << "\n";
    } else {
      std::cout << all.error_count() << " error" << (all.error_count() == 1 ? "" : "s") << ", " << all.warning_count()
                << " warning" << (all.warning_count() == 1 ? "" : "s") << "\n";
    }
  }
  return all.has_errors() ? kExitErrors : kExitOk;
}

}  // namespace

Command add_check_command(CLI::App& app) {
  auto options = std::make_shared<CheckOptions>();
  CLI::App* sub = app.add_subcommand("check", "Parse and check a PDDL domain, and a problem against it");
  sub->add_option("DOMAIN", options->domain, "domain file")->required();
  sub->add_option("PROBLEM", options->problem, "problem file");
  sub->add_flag("--json", options->json, "print {\"diagnostics\":[...]} as JSON");
  sub->add_flag("--invariants", options->invariants,
                "also list the domain's state invariants (\"each block is in exactly one place\")");
  sub->footer("Exit status: 0 clean (warnings allowed), 1 errors, 2 usage.");
  return [options] { return run_check(*options); };
}

}  // namespace nesy::cli
