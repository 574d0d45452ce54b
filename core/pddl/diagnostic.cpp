#include "pddl/diagnostic.h"

#include <utility>

namespace nesy::pddl {

std::string_view to_string(Severity severity) {
  switch (severity) {
    case Severity::Error:
      return "error";
    case Severity::Warning:
      return "warning";
    case Severity::Note:
      return "note";
  }
  return "error";
}

Diagnostic* Diagnostics::add(Diagnostic diagnostic) {
  if (diagnostic.severity == Severity::Error) ++errors_;
  if (diagnostic.severity == Severity::Warning) ++warnings_;
  if (items_.size() >= limit_) {
    if (dropped_++ == 0) {
      items_.push_back(Diagnostic{Severity::Note,
                                  "pddl.too-many-diagnostics",
                                  diagnostic.file,
                                  diagnostic.range,
                                  "too many diagnostics; the rest are not shown",
                                  {},
                                  {}});
    }
    return nullptr;
  }
  items_.push_back(std::move(diagnostic));
  return &items_.back();
}

Diagnostic* Diagnostics::error(std::string code, std::string file, SourceRange range, std::string message,
                               std::string hint) {
  return add(
      Diagnostic{Severity::Error, std::move(code), std::move(file), range, std::move(message), std::move(hint), {}});
}

Diagnostic* Diagnostics::warning(std::string code, std::string file, SourceRange range, std::string message,
                                 std::string hint) {
  return add(
      Diagnostic{Severity::Warning, std::move(code), std::move(file), range, std::move(message), std::move(hint), {}});
}

void Diagnostics::append(const Diagnostics& other) {
  for (const Diagnostic& d : other.items_) {
    if (d.code == "pddl.too-many-diagnostics") continue;
    add(d);
  }
}

}  // namespace nesy::pddl
