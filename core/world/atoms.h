#pragma once

// World state ↔ the :init atoms of resources/domains/blocksworld.pddl, both ways. A state
// read from atoms (what an LLM wrote) is checked against the domain's invariants: each
// block in exactly one place, `clear` iff nothing stands on the block, `clear-table` iff
// nothing stands on the section, one stack base per section, `arm-empty` iff nothing held.

#include <optional>
#include <string>
#include <vector>

#include "pddl/ast.h"
#include "world/issue.h"
#include "world/world.h"

namespace nesy::world {

[[nodiscard]] pddl::Atom make_atom(std::string predicate, std::vector<std::string> args);

// arm-empty / holding, then each block's on-table / on (in block order), then clear, then
// clear-table (sections, then the basket). Expects a consistent world (check_world).
[[nodiscard]] std::vector<pddl::Atom> to_atoms(const World& world);

struct AtomsToWorld {
  std::optional<World> world;  // set when there are no issues
  Issues issues;
  [[nodiscard]] bool ok() const { return world.has_value(); }
};

// The blocks and cell of `like` (colours, letters, poses), placed as `atoms` say. Every
// problem is reported, not just the first. A held block's arm is unknown (the domain has
// one `holding`): its Support::Held id is "".
[[nodiscard]] AtomsToWorld from_atoms(const World& like, const std::vector<pddl::Atom>& atoms);

// Which atoms of `expected` are missing from `actual` and which are extra, as "(on a b)"
// strings, sorted: the perception-mismatch check of the pipeline (docs/pipeline.md).
struct AtomDiff {
  std::vector<std::string> missing;
  std::vector<std::string> extra;
  [[nodiscard]] bool empty() const { return missing.empty() && extra.empty(); }
};
[[nodiscard]] AtomDiff diff_atoms(const std::vector<pddl::Atom>& expected, const std::vector<pddl::Atom>& actual);

}  // namespace nesy::world
