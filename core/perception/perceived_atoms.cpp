#include "perception/perceived_atoms.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

#include "pddl/writer.h"
#include "perception/lifting.h"
#include "world/atoms.h"
#include "world/object_label.h"

namespace nesy::perception {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool is_basket(const Detection& d) {
  return d.label == "basket" ||
         (d.colour.empty() && d.letter.empty() && lower(d.label).find("basket") != std::string::npos);
}

std::string block_name(const Detection& d, const world::World* known) {
  if (known != nullptr) {
    const std::string label = !d.letter.empty() ? "block " + d.letter : d.colour + " block";
    if (!d.letter.empty() || !d.colour.empty()) {
      const world::LabelMatch m = world::resolve_label(*known, label);
      if (m.block) return *m.block;
    }
  }
  if (!d.letter.empty()) return lower(d.letter);
  return lower(d.colour);
}

PerceivedAtom make(std::string predicate, std::vector<std::string> args, std::vector<int> evidence, double confidence) {
  PerceivedAtom a;
  a.atom = world::make_atom(std::move(predicate), std::move(args));
  a.text = pddl::to_pddl(a.atom);
  a.detections = std::move(evidence);
  a.confidence = std::clamp(confidence, 0.0, 1.0);
  return a;
}

}  // namespace

std::vector<pddl::Atom> PerceivedAtoms::plain() const {
  std::vector<pddl::Atom> out;
  out.reserve(atoms.size());
  for (const PerceivedAtom& a : atoms) out.push_back(a.atom);
  return out;
}

bool is_perceived_predicate(const std::string& predicate) {
  return predicate == "on-table" || predicate == "on" || predicate == "clear" || predicate == "clear-table";
}

PerceivedAtoms perceive_atoms(const std::vector<Detection>& detections, const world::Cell& cell,
                              const world::World* known, double block_size) {
  PerceivedAtoms out;
  out.names.resize(detections.size());
  // Blocks with a 3D box take part in the geometry; the basket is a table object.
  std::vector<int> blocks;
  int basket = -1;
  std::map<std::string, int> taken;
  for (std::size_t i = 0; i < detections.size(); ++i) {
    const Detection& d = detections[i];
    const int index = static_cast<int>(i);
    if (is_basket(d)) {
      if (basket < 0 || d.score > detections[static_cast<std::size_t>(basket)].score) basket = index;
      continue;
    }
    if (!d.box3d) {
      out.notes.push_back("detection " + std::to_string(i) + " ('" + d.label + "'): no 3D box (no depth), so no place");
      continue;
    }
    blocks.push_back(index);
    const std::string name = block_name(d, known);
    if (name.empty()) {
      out.notes.push_back("detection " + std::to_string(i) + ": a block whose colour and letter could not be read");
      continue;
    }
    if (const auto it = taken.find(name); it != taken.end()) {
      out.notes.push_back("detections " + std::to_string(it->second) + " and " + std::to_string(i) +
                          " both look like '" + name + "'; neither is named");
      out.names[static_cast<std::size_t>(it->second)].clear();
      continue;
    }
    taken.emplace(name, index);
    out.names[i] = name;
  }
  if (basket >= 0) out.names[static_cast<std::size_t>(basket)] = cell.basket.id;

  std::vector<Box3d> boxes;
  for (const int i : blocks) boxes.push_back(*detections[static_cast<std::size_t>(i)].box3d);
  const std::vector<Support3d> supports = infer_supports(boxes, cell, block_size);

  const auto score = [&](int i) { return detections[static_cast<std::size_t>(i)].score; };
  const auto name = [&](int i) { return out.names[static_cast<std::size_t>(i)]; };
  std::set<int> covered;           // blocks with something on them
  std::set<std::string> occupied;  // table objects with a block on them
  std::vector<PerceivedAtom> placed, clear, clear_table;
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const int i = blocks[k];
    const Support3d& s = supports[k];
    if (s.kind == Support3d::Kind::Block) {
      const int below = blocks[static_cast<std::size_t>(s.below)];
      covered.insert(below);
      if (name(i).empty() || name(below).empty()) continue;
      placed.push_back(make("on", {name(i), name(below)}, {i, below}, std::min({score(i), score(below), s.fit})));
    } else if (s.kind == Support3d::Kind::Table) {
      occupied.insert(s.table_object);
      if (name(i).empty()) continue;
      std::vector<int> evidence{i};
      double confidence = std::min(score(i), s.fit);
      if (s.table_object == cell.basket.id) {
        if (basket >= 0) {
          evidence.push_back(basket);
          confidence = std::min(confidence, score(basket));
        } else {
          confidence *= 0.5;  // in the basket's place, but the basket itself was not seen
        }
      }
      placed.push_back(make("on-table", {name(i), s.table_object}, evidence, confidence));
    } else {
      out.notes.push_back("detection " + std::to_string(i) + " ('" + name(i) +
                          "'): neither on a table object nor on another block");
      if (!s.table_object.empty()) occupied.insert(s.table_object);  // something is there
    }
  }
  for (const int i : blocks) {
    if (covered.count(i) != 0 || name(i).empty()) continue;
    clear.push_back(make("clear", {name(i)}, {i}, score(i)));
  }
  for (const std::string& t : cell.table_objects()) {
    if (occupied.count(t) != 0) continue;
    if (t == cell.basket.id) {
      if (basket < 0) {
        out.notes.push_back("the basket was not seen: (clear-table " + t + ") not derived");
        continue;
      }
      clear_table.push_back(make("clear-table", {t}, {basket}, score(basket)));
    } else {
      // Nothing seen there: as sure as the detector is that it sees everything, which an
      // unplaced block makes doubtful.
      const bool doubt = std::any_of(supports.begin(), supports.end(),
                                     [](const Support3d& s) { return s.kind == Support3d::Kind::Unknown; });
      clear_table.push_back(make("clear-table", {t}, {}, doubt ? 0.5 : 0.9));
    }
  }
  for (auto* group : {&placed, &clear, &clear_table}) {
    for (PerceivedAtom& a : *group) out.atoms.push_back(std::move(a));
  }
  return out;
}

PerceptionComparison compare_with_init(const PerceivedAtoms& perceived, const std::vector<pddl::Atom>& init) {
  PerceptionComparison out;
  std::vector<pddl::Atom> expected;
  for (const pddl::Atom& a : init) {
    if (is_perceived_predicate(a.predicate)) expected.push_back(a);
  }
  const world::AtomDiff diff = world::diff_atoms(expected, perceived.plain());
  const auto by_text = [&](const std::string& text) -> const PerceivedAtom* {
    for (const PerceivedAtom& a : perceived.atoms) {
      if (a.text == text) return &a;
    }
    return nullptr;
  };
  for (const std::string& text : diff.extra) {
    AtomDisagreement d;
    d.atom = text;
    if (const PerceivedAtom* a = by_text(text)) {
      d.detections = a->detections;
      d.confidence = a->confidence;
      d.evidence = "perceived " + text;
    }
    out.extra.push_back(std::move(d));
  }
  for (const std::string& text : diff.missing) {
    AtomDisagreement d;
    d.atom = text;
    // What perception says instead: where it puts the block (a missing on / on-table), or
    // what it sees standing on the block or table object (a missing clear / clear-table).
    const auto it =
        std::find_if(expected.begin(), expected.end(), [&](const pddl::Atom& a) { return pddl::to_pddl(a) == text; });
    if (it != expected.end() && !it->args.empty()) {
      const std::string& subject = it->args.front().name;
      const bool placement = it->predicate == "on" || it->predicate == "on-table";
      for (const PerceivedAtom& a : perceived.atoms) {
        if (a.atom.predicate != "on" && a.atom.predicate != "on-table") continue;
        const std::size_t arg = placement ? 0 : 1;
        if (a.atom.args.size() <= arg || a.atom.args[arg].name != subject) continue;
        d.detections.insert(d.detections.end(), a.detections.begin(), a.detections.end());
        d.confidence = std::max(d.confidence, a.confidence);
        d.evidence += (d.evidence.empty() ? "perceived " : ", ") + a.text;
      }
    }
    out.missing.push_back(std::move(d));
  }
  return out;
}

}  // namespace nesy::perception
