#pragma once

// Static checks of a domain on its own and of a problem against its domain: everything
// that can be wrong with names, arities and types before anything is grounded or planned.
// Errors make a file unusable; warnings flag what is legal but probably not meant.

#include <string>

#include "pddl/ast.h"
#include "pddl/diagnostic.h"
#include "pddl/domain_index.h"

namespace nesy::pddl {

void check_domain(const Domain& domain, const std::string& file, Diagnostics& diagnostics);

// Assumes the domain has been checked (its own errors are not repeated here).
void check_problem(const DomainIndex& domain, const Problem& problem, const std::string& file,
                   Diagnostics& diagnostics);

}  // namespace nesy::pddl
