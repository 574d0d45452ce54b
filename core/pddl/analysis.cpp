#include "pddl/analysis.h"

#include "pddl/checker.h"
#include "pddl/domain_index.h"
#include "pddl/parse.h"

namespace nesy::pddl {

Analysis analyze(const SourceText& domain, const SourceText* problem) {
  Analysis a;
  a.domain = parse_domain(domain.text, domain.path, a.diagnostics);
  const bool domain_parsed = a.domain && !a.diagnostics.has_errors();
  if (domain_parsed) check_domain(*a.domain, domain.path, a.diagnostics);
  if (problem == nullptr) return a;

  Diagnostics problem_diagnostics;
  a.problem = parse_problem(problem->text, problem->path, problem_diagnostics);
  const bool problem_parsed = a.problem && !problem_diagnostics.has_errors();
  if (problem_parsed && domain_parsed) {
    const DomainIndex index(*a.domain);
    check_problem(index, *a.problem, problem->path, problem_diagnostics);
  }
  a.diagnostics.append(problem_diagnostics);
  return a;
}

}  // namespace nesy::pddl
