#pragma once

#include <cstdint>

namespace nesy::pddl {

// A position in a source text. Lines and columns are 1-based; columns count bytes,
// which is what editors (QScintilla) and compilers report for ASCII PDDL.
struct SourcePos {
  std::uint32_t line = 0;
  std::uint32_t column = 0;
  std::uint32_t offset = 0;  // byte offset from the start of the text

  [[nodiscard]] bool valid() const { return line > 0; }
  friend bool operator==(const SourcePos&, const SourcePos&) = default;
};

// A half-open byte range [begin, end) in one source text.
struct SourceRange {
  SourcePos begin;
  SourcePos end;

  [[nodiscard]] bool valid() const { return begin.valid(); }
  friend bool operator==(const SourceRange&, const SourceRange&) = default;
};

}  // namespace nesy::pddl
