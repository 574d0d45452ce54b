#include "pddl/ast.h"

#include <algorithm>

namespace nesy::pddl {

bool Domain::has_requirement(std::string_view requirement) const {
  return std::any_of(requirements.begin(), requirements.end(),
                     [&](const Requirement& r) { return r.name == requirement; });
}

}  // namespace nesy::pddl
