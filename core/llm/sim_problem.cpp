#include "llm/sim_problem.h"

#include <algorithm>
#include <set>
#include <vector>

#include "pddl/writer.h"

namespace nesy::llm {

namespace {

using world::SeededRandom;

// Every atom of the goal condition (a conjunction of atoms, or one atom).
void goal_atoms(pddl::Condition& c, std::vector<pddl::Atom*>& out) {
  if (c.kind == pddl::Condition::Kind::Atom) out.push_back(&c.atom);
  for (pddl::Condition& child : c.children) goal_atoms(child, out);
}

std::vector<pddl::Atom*> goal_atoms(pddl::Problem& p) {
  std::vector<pddl::Atom*> out;
  goal_atoms(p.goal, out);
  return out;
}

std::vector<pddl::Atom*> init_atoms(pddl::Problem& p) {
  std::vector<pddl::Atom*> out;
  for (pddl::Atom& a : p.init) out.push_back(&a);
  return out;
}

// a ↔ b in every argument of `atoms`.
void swap_names(const std::vector<pddl::Atom*>& atoms, const std::string& a, const std::string& b) {
  for (pddl::Atom* atom : atoms) {
    for (pddl::Term& t : atom->args) {
      if (t.name == a)
        t.name = b;
      else if (t.name == b)
        t.name = a;
    }
  }
}

std::set<std::string> as_set(const std::vector<pddl::Atom*>& atoms) {
  std::set<std::string> out;
  for (const pddl::Atom* a : atoms) out.insert(pddl::to_pddl(*a));
  return out;
}

bool domain_name(pddl::Problem& p, SeededRandom& random) {
  std::vector<std::string> wrong;
  for (const char* n : {"blocks-world", "blocks_world", "blockworld", "blocksworld-domain", "blocks"}) {
    if (p.domain_name != n) wrong.emplace_back(n);
  }
  p.domain_name = random.pick(wrong);
  return true;
}

// The uses of one block get a decorated name; :objects keeps the plain one.
bool object_name(pddl::Problem& p, const world::World& w, SeededRandom& random) {
  if (w.blocks.empty()) return false;
  const std::string& block = w.blocks[random.index(w.blocks.size())].id;
  const std::vector<std::string> decorated = {block + "_block", block + "-block", block + "block"};
  const std::string& name = random.pick(decorated);
  std::vector<pddl::Atom*> atoms = init_atoms(p);
  for (pddl::Atom* a : goal_atoms(p)) atoms.push_back(a);
  for (pddl::Atom* atom : atoms) {
    for (pddl::Term& t : atom->args) {
      if (t.name == block) t.name = name;
    }
  }
  return true;
}

bool on_vs_on_table(pddl::Problem& p, SeededRandom& random) {
  std::vector<pddl::Atom*> candidates;
  std::vector<pddl::Atom*> atoms = init_atoms(p);
  for (pddl::Atom* a : goal_atoms(p)) atoms.push_back(a);
  for (pddl::Atom* a : atoms) {
    if (a->predicate == "on" || a->predicate == "on-table") candidates.push_back(a);
  }
  if (candidates.empty()) return false;
  pddl::Atom* a = random.pick(candidates);
  a->predicate = a->predicate == "on" ? "on-table" : "on";
  return true;
}

bool initial_relation(pddl::Problem& p, const world::World& w, SeededRandom& random) {
  if (w.blocks.size() < 2) return false;
  const std::size_t i = random.index(w.blocks.size());
  std::size_t j = random.index(w.blocks.size() - 1);
  if (j >= i) ++j;
  const std::vector<pddl::Atom*> atoms = init_atoms(p);
  const std::set<std::string> before = as_set(atoms);
  swap_names(atoms, w.blocks[i].id, w.blocks[j].id);
  return as_set(atoms) != before;
}

bool goal_order(pddl::Problem& p, const world::World& w, SeededRandom& random) {
  const std::vector<pddl::Atom*> atoms = goal_atoms(p);
  std::vector<std::string> subjects;  // the blocks the goal moves, in goal order
  for (const pddl::Atom* a : atoms) {
    if (!a->args.empty() && std::find(subjects.begin(), subjects.end(), a->args[0].name) == subjects.end())
      subjects.push_back(a->args[0].name);
  }
  if (subjects.empty()) return false;
  std::string a, b;
  if (subjects.size() >= 2) {
    const std::size_t i = random.index(subjects.size());
    std::size_t j = random.index(subjects.size() - 1);
    if (j >= i) ++j;
    a = subjects[i];
    b = subjects[j];
  } else {  // one block moves (pick-and-place): the simulator took another one for it
    std::vector<std::string> others;
    for (const world::Block& blk : w.blocks) {
      if (blk.id != subjects.front()) others.push_back(blk.id);
    }
    if (others.empty()) return false;
    a = subjects.front();
    b = random.pick(others);
  }
  const std::set<std::string> before = as_set(atoms);
  swap_names(atoms, a, b);
  return as_set(atoms) != before;
}

// Drops the ')' that closes one :init fact.
bool unbalanced(std::string& text, SeededRandom& random) {
  const std::size_t init = text.find("(:init");
  const std::size_t goal = text.find("(:goal");
  if (init == std::string::npos || goal == std::string::npos) return false;
  std::vector<std::size_t> closers;  // positions of the ')' ending each fact line
  for (std::size_t line = text.find('\n', init); line != std::string::npos && line < goal;
       line = text.find('\n', line + 1)) {
    const std::size_t start = text.find_first_not_of(' ', line + 1);
    if (start == std::string::npos || start >= goal || text[start] != '(') continue;
    const std::size_t close = text.find(')', start);
    if (close != std::string::npos && close < goal) closers.push_back(close);
  }
  if (closers.empty()) return false;
  text.erase(random.pick(closers), 1);
  return true;
}

}  // namespace

SimulatedText simulated_problem(const world::World& world, const world::StructuredGoal& goal,
                                const world::ProblemOptions& options, std::optional<FaultKind> fault,
                                SeededRandom& random) {
  pddl::Problem problem = world::make_problem(world, goal, options);
  bool applied = false;
  if (fault) {
    switch (*fault) {
      case FaultKind::DomainName:
        applied = domain_name(problem, random);
        break;
      case FaultKind::ObjectName:
        applied = object_name(problem, world, random);
        break;
      case FaultKind::OnVsOnTable:
        applied = on_vs_on_table(problem, random);
        break;
      case FaultKind::InitialRelation:
        applied = initial_relation(problem, world, random);
        break;
      case FaultKind::GoalOrder:
        applied = goal_order(problem, world, random);
        break;
      case FaultKind::UnbalancedParens:
      case FaultKind::PoseBeforeGrasp:
      case FaultKind::MisspelledPrimitive:
        break;
    }
    if (!applied && *fault != FaultKind::UnbalancedParens) problem = world::make_problem(world, goal, options);
  }
  SimulatedText out{pddl::write_problem(problem), std::nullopt};
  if (fault == FaultKind::UnbalancedParens) applied = unbalanced(out.text, random);
  if (applied) out.fault = fault;
  return out;
}

}  // namespace nesy::llm
