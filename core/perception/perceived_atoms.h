#pragma once

// From detections alone to the :init atoms of resources/domains/blocksworld.pddl that a
// camera can support — (on-table b t), (on a b), (clear b), (clear-table t) — each with
// the detections it rests on and a confidence. The pipeline compares them with the
// problem an LLM wrote (compare_with_init: problem.semantic.perception-mismatch).
// `arm-empty` and `holding` are not derived: a top-down camera does not see the grippers.

#include <string>
#include <vector>

#include "pddl/ast.h"
#include "perception/detection.h"
#include "world/cell.h"
#include "world/world.h"

namespace nesy::perception {

struct PerceivedAtom {
  pddl::Atom atom;
  std::string text;             // "(on x green)"
  std::vector<int> detections;  // indices into the detections it was derived from
  double confidence = 0;        // the lowest score among them, times the geometry's fit
};

struct PerceivedAtoms {
  std::vector<std::string> names;    // per detection: the object it is ("red", "x", "basket"), "" if unnamed
  std::vector<PerceivedAtom> atoms;  // on-table / on per block, then clear, then clear-table
  std::vector<std::string> notes;    // what could not be derived and why, one line each
  [[nodiscard]] std::vector<pddl::Atom> plain() const;
};

// Block names: with `known` (the scene's world, when there is one), a detection's label
// ("block X", "blue block") is resolved the way programs name blocks
// (world::resolve_label), giving the scene's ids; without it, or when the label does not
// resolve, the id convention of world files and the scenario generator: the letter in
// lower case for a letter block, else the colour. A block with neither, or a name taken
// twice, stays unnamed and its atoms are left out (and noted).
[[nodiscard]] PerceivedAtoms perceive_atoms(const std::vector<Detection>& detections, const world::Cell& cell,
                                            const world::World* known = nullptr, double block_size = world::kBlockSize);

// Perceived atoms against a problem's :init, over the predicates perception derives
// (others, like arm-empty, are ignored).
struct AtomDisagreement {
  std::string atom;             // "(on red green)"
  std::vector<int> detections;  // missing: the detections of the perceived atoms that contradict it
  double confidence = 0;        // extra: the perceived atom's; missing: its strongest contradiction's
  std::string evidence;         // "perceived (on-table red t5)"; "" when nothing perceived speaks to it
};
struct PerceptionComparison {
  std::vector<AtomDisagreement> missing;  // in :init, not perceived
  std::vector<AtomDisagreement> extra;    // perceived, not in :init
  [[nodiscard]] bool agrees() const { return missing.empty() && extra.empty(); }
};
[[nodiscard]] PerceptionComparison compare_with_init(const PerceivedAtoms& perceived,
                                                     const std::vector<pddl::Atom>& init);

// The predicates perceive_atoms derives.
[[nodiscard]] bool is_perceived_predicate(const std::string& predicate);

}  // namespace nesy::perception
