#pragma once

#include <cstddef>
#include <string>

namespace nesy::pddl {

// A large, valid blocksworld problem of about `bytes` bytes for the parse benchmark and
// the memory tests: blocks in towers of eight, the goal reverses each tower. Typed, for
// resources/domains/blocksworld.pddl's types `block` and `table`. Deterministic.
[[nodiscard]] std::string synthetic_blocksworld_problem(std::size_t bytes);

}  // namespace nesy::pddl
