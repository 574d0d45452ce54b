#pragma once

// Small helpers shared by the PDDL suites: read test files, parse text, and find the
// diagnostics a test expects.

#include <QtTest>
#include <fstream>
#include <sstream>
#include <string>

#include "pddl/checker.h"
#include "pddl/diagnostic_format.h"
#include "pddl/domain_index.h"
#include "pddl/parse.h"

namespace nesy::test {

inline std::string data_path(const std::string& relative) {
  return std::string(NESY_TEST_DATA_DIR) + "/" + relative;
}
inline std::string resource_path(const std::string& relative) {
  return std::string(NESY_RESOURCE_DIR) + "/" + relative;
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) qFatal("cannot read test file %s", path.c_str());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// All diagnostics as text, for failure messages.
inline std::string dump(const pddl::Diagnostics& diags) {
  std::string out;
  for (const auto& d : diags.items()) out += pddl::format_diagnostic(d, {});
  return out;
}

inline const pddl::Diagnostic* find_code(const pddl::Diagnostics& diags, const std::string& code) {
  for (const auto& d : diags.items()) {
    if (d.code == code) return &d;
  }
  return nullptr;
}

// Parses and checks a problem against a domain text; diagnostics of both go to `diags`.
inline void check_texts(const std::string& domain_text, const std::string& problem_text, pddl::Diagnostics& diags) {
  const auto domain = pddl::parse_domain(domain_text, "domain.pddl", diags);
  if (!domain || diags.has_errors()) return;
  pddl::check_domain(*domain, "domain.pddl", diags);
  const auto problem = pddl::parse_problem(problem_text, "problem.pddl", diags);
  if (!problem || diags.has_errors()) return;
  const pddl::DomainIndex index(*domain);
  pddl::check_problem(index, *problem, "problem.pddl", diags);
}

}  // namespace nesy::test
