#pragma once

// A broken invariant of a world state, whether it came from a scene file, a generator or
// the :init of a problem the LLM wrote. `code` is stable (docs/world.md); the pipeline maps
// every world.* code to problem.semantic.invariant.

#include <string>
#include <vector>

namespace nesy::world {

struct Issue {
  std::string code;
  std::string message;
  friend bool operator==(const Issue&, const Issue&) = default;
};

using Issues = std::vector<Issue>;

}  // namespace nesy::world
