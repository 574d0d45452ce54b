#pragma once

// Finding the artifact in a chatty reply: "Sure! Here is the problem: ```pddl ... ```
// Let me know ...". The rules (docs/llm-prompts.md):
//  - Line endings are normalised (CRLF, CR → LF) before anything else.
//  - Fenced blocks (``` or ~~~, any info string) are found first. A block with no closing
//    fence runs to the end of the reply; a line that ends in ``` closes the block too.
//  - PDDL: a block holding `(define (problem` (or `(define (domain`), whatever its info
//    string (pddl, lisp, none). Without one, `(define (problem ...` is looked for in the
//    prose and taken up to its balancing ')' (comments skipped). Failing both, the last
//    ```pddl / ```lisp block is returned anyway, so that the checker can say what is wrong.
//  - Program: a ```python / ```py block, or an unlabelled block that is not PDDL; without
//    fences, the last run of lines that read as Python statements.
//  - Several candidates: the LAST COMPLETE one (closed fence and, for PDDL, balanced
//    parentheses), because a reply that corrects itself puts the correction last; when
//    none is complete, the last one (a reply cut off by max_tokens, or a real syntax
//    error the checker must report rather than this function hide).

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace nesy::llm {

enum class Artifact { Problem, Domain, Program };

struct Extraction {
  std::string text;        // LF line endings; blank lines around it trimmed; ends with '\n'
  std::string fence_info;  // "pddl", "python", "" (unlabelled or unfenced), lower-case
  bool fenced = false;
  bool complete = true;        // closed fence and, for PDDL, balanced parentheses
  std::size_t candidates = 0;  // blocks of the wanted kind the reply held
};

struct ExtractResult {
  std::optional<Extraction> block;
  std::string error;  // when !ok(): one line for an llm.format error
  [[nodiscard]] bool ok() const { return block.has_value(); }
};

[[nodiscard]] ExtractResult extract(std::string_view reply, Artifact want);

}  // namespace nesy::llm
