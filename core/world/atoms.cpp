#include "world/atoms.h"

#include <algorithm>
#include <map>
#include <set>

#include "pddl/writer.h"

namespace nesy::world {

namespace {

bool is_held(const Block& b) {
  return b.on.kind == Support::Kind::Held;
}

std::set<std::string> as_strings(const std::vector<pddl::Atom>& atoms) {
  std::set<std::string> out;
  for (const pddl::Atom& a : atoms) out.insert(pddl::to_pddl(a));
  return out;
}

// The predicates of the domain with their arity and the kind of each argument.
enum class Arg { Block, Table };
const std::map<std::string, std::vector<Arg>, std::less<>>& signatures() {
  static const std::map<std::string, std::vector<Arg>, std::less<>> s = {
      {"on", {Arg::Block, Arg::Block}}, {"on-table", {Arg::Block, Arg::Table}},
      {"clear", {Arg::Block}},          {"clear-table", {Arg::Table}},
      {"holding", {Arg::Block}},        {"arm-empty", {}}};
  return s;
}

// Names, arity and argument kinds; returns false (with an issue) when the atom is unusable.
bool well_formed(const World& like, const pddl::Atom& atom, Issues& issues) {
  const std::string text = pddl::to_pddl(atom);
  const auto sig = signatures().find(atom.predicate);
  if (sig == signatures().end()) {
    issues.push_back({"world.unknown-predicate", text + ": '" + atom.predicate + "' is not a blocksworld predicate"});
    return false;
  }
  if (atom.args.size() != sig->second.size()) {
    issues.push_back({"world.arity",
                      text + ": '" + atom.predicate + "' takes " + std::to_string(sig->second.size()) + " arguments"});
    return false;
  }
  for (std::size_t i = 0; i < atom.args.size(); ++i) {
    const std::string& name = atom.args[i].name;
    const bool ok = sig->second[i] == Arg::Block ? like.block(name) != nullptr : like.cell.is_table_object(name);
    if (!ok) {
      issues.push_back(
          {"world.unknown-object", text + ": '" + name + "' is not a " +
                                       (sig->second[i] == Arg::Block ? "block" : "table section or the basket") +
                                       " of the scene"});
      return false;
    }
  }
  return true;
}

}  // namespace

pddl::Atom make_atom(std::string predicate, std::vector<std::string> args) {
  pddl::Atom atom;
  atom.predicate = std::move(predicate);
  for (std::string& a : args) atom.args.push_back(pddl::Term{std::move(a), false, {}});
  return atom;
}

std::vector<pddl::Atom> to_atoms(const World& world) {
  std::vector<pddl::Atom> atoms;
  const bool any_held = std::any_of(world.blocks.begin(), world.blocks.end(), is_held);
  if (!any_held) atoms.push_back(make_atom("arm-empty", {}));
  for (const Block& b : world.blocks) {
    switch (b.on.kind) {
      case Support::Kind::Table:
        atoms.push_back(make_atom("on-table", {b.id, b.on.id}));
        break;
      case Support::Kind::Block:
        atoms.push_back(make_atom("on", {b.id, b.on.id}));
        break;
      case Support::Kind::Held:
        atoms.push_back(make_atom("holding", {b.id}));
        break;
    }
  }
  for (const Block& b : world.blocks) {
    if (!is_held(b) && world.block_on(b.id) == nullptr) atoms.push_back(make_atom("clear", {b.id}));
  }
  for (const std::string& t : world.cell.table_objects()) {
    if (world.block_on(t) == nullptr) atoms.push_back(make_atom("clear-table", {t}));
  }
  return atoms;
}

AtomsToWorld from_atoms(const World& like, const std::vector<pddl::Atom>& atoms) {
  AtomsToWorld result;
  Issues& issues = result.issues;
  std::map<std::string, std::vector<std::string>, std::less<>> places;  // block → the atoms placing it
  std::map<std::string, Support, std::less<>> support;
  std::set<std::string, std::less<>> clear, clear_table;
  std::size_t arm_empty = 0;
  for (const pddl::Atom& atom : atoms) {
    if (!well_formed(like, atom, issues)) continue;
    const std::string text = pddl::to_pddl(atom);
    const auto place = [&](const std::string& block, Support s) {
      auto& list = places[block];
      if (std::find(list.begin(), list.end(), text) != list.end()) return;  // a repeated fact
      list.push_back(text);
      support.emplace(block, std::move(s));
    };
    if (atom.predicate == "on")
      place(atom.args[0].name, Support::block(atom.args[1].name));
    else if (atom.predicate == "on-table")
      place(atom.args[0].name, Support::table(atom.args[1].name));
    else if (atom.predicate == "holding")
      place(atom.args[0].name, Support::held(""));
    else if (atom.predicate == "clear")
      clear.insert(atom.args[0].name);
    else if (atom.predicate == "clear-table")
      clear_table.insert(atom.args[0].name);
    else if (atom.predicate == "arm-empty")
      arm_empty = 1;
  }

  World world{like.cell, like.blocks};
  for (Block& b : world.blocks) {
    const auto it = places.find(b.id);
    if (it == places.end()) {
      issues.push_back({"world.no-place", "block '" + b.id + "' is nowhere: no on, on-table or holding fact names it"});
      continue;
    }
    if (it->second.size() > 1) {
      std::string list;
      for (const std::string& a : it->second) list += (list.empty() ? "" : ", ") + a;
      issues.push_back({"world.two-places", "block '" + b.id + "' is in " + std::to_string(it->second.size()) +
                                                " places at once: " + list});
      continue;
    }
    b.on = support.at(b.id);
  }
  if (!issues.empty()) return result;  // the relations below need every block placed once

  const Issues structure = check_world(world);
  issues.insert(issues.end(), structure.begin(), structure.end());
  if (!issues.empty()) return result;

  for (const Block& b : world.blocks) {
    const Block* above = world.block_on(b.id);
    const bool should_be_clear = !is_held(b) && above == nullptr;
    if (clear.count(b.id) != 0 && !should_be_clear) {
      issues.push_back({"world.clear", "(clear " + b.id + ") is stated, but " +
                                           (above != nullptr ? "'" + above->id + "' stands on it" : "it is held")});
    } else if (clear.count(b.id) == 0 && should_be_clear) {
      issues.push_back({"world.clear", "(clear " + b.id + ") is missing: nothing stands on '" + b.id + "'"});
    }
  }
  for (const std::string& t : world.cell.table_objects()) {
    const Block* above = world.block_on(t);
    if (clear_table.count(t) != 0 && above != nullptr) {
      issues.push_back(
          {"world.clear-table", "(clear-table " + t + ") is stated, but '" + above->id + "' stands on it"});
    } else if (clear_table.count(t) == 0 && above == nullptr) {
      issues.push_back({"world.clear-table", "(clear-table " + t + ") is missing: nothing stands on '" + t + "'"});
    }
  }
  const bool any_held = std::any_of(world.blocks.begin(), world.blocks.end(), is_held);
  if (arm_empty != 0 && any_held) issues.push_back({"world.arm", "(arm-empty) is stated, but a block is held"});
  if (arm_empty == 0 && !any_held) issues.push_back({"world.arm", "(arm-empty) is missing: no block is held"});

  if (issues.empty()) result.world = std::move(world);
  return result;
}

AtomDiff diff_atoms(const std::vector<pddl::Atom>& expected, const std::vector<pddl::Atom>& actual) {
  const std::set<std::string> want = as_strings(expected);
  const std::set<std::string> have = as_strings(actual);
  AtomDiff diff;
  std::set_difference(want.begin(), want.end(), have.begin(), have.end(), std::back_inserter(diff.missing));
  std::set_difference(have.begin(), have.end(), want.begin(), want.end(), std::back_inserter(diff.extra));
  return diff;
}

}  // namespace nesy::world
