#include "planner/state_packer.h"

#include <algorithm>
#include <bit>

namespace nesy::planner {

StatePacker::StatePacker(const Task& task) : fact_words_(std::max<std::size_t>(1, (task.fact_count() + 63) / 64)) {
  // Fast Downward's greedy cover: take the group with the most facts not yet covered,
  // until no group covers two more; every remaining fact is a variable of its own.
  std::vector<char> covered(task.fact_count(), 0);
  std::vector<const FactGroup*> open;
  for (const FactGroup& g : task.groups) open.push_back(&g);
  for (;;) {
    const FactGroup* best = nullptr;
    std::size_t best_count = 1;
    for (const FactGroup* g : open) {
      const auto count = static_cast<std::size_t>(
          std::count_if(g->facts.begin(), g->facts.end(), [&](FactId f) { return !covered[f]; }));
      if (count > best_count) {
        best = g;
        best_count = count;
      }
    }
    if (best == nullptr) break;
    Variable v;
    for (FactId f : best->facts) {
      if (!covered[f]) v.facts.push_back(f);
      covered[f] = 1;
    }
    // "None of them" is a value unless one of exactly these facts always holds.
    v.has_none = !best->exactly_one || v.facts.size() != best->facts.size();
    variables_.push_back(std::move(v));
    std::erase(open, best);
  }
  for (FactId f = 0; f < task.fact_count(); ++f) {
    if (!covered[f]) variables_.push_back(Variable{{f}, true});
  }

  // Lay the variables out in words, none straddling a word boundary.
  slot_of_fact_.assign(task.fact_count(), {});
  std::uint32_t word = 0, shift = 0;
  for (std::uint32_t i = 0; i < variables_.size(); ++i) {
    Variable& v = variables_[i];
    const std::size_t values = v.facts.size() + (v.has_none ? 1 : 0);
    v.width = values <= 1 ? 0 : static_cast<std::uint32_t>(std::bit_width(values - 1));
    if (shift + v.width > 64) {
      ++word;
      shift = 0;
    }
    if (v.width > 0) {  // a variable with one value takes no bits (and no shift by 64)
      v.word = word;
      v.shift = shift;
      shift += v.width;
    }
    packed_bits_ += v.width;
    for (std::size_t k = 0; k < v.facts.size(); ++k) slot_of_fact_[v.facts[k]] = {i, k + (v.has_none ? 1 : 0)};
  }
  packed_words_ = word + 1;
}

void StatePacker::pack(std::span<const Word> facts, std::span<Word> packed) const {
  std::fill(packed.begin(), packed.end(), Word{0});
  // Only true facts write anything: a state has about one per variable.
  for (std::size_t w = 0; w < facts.size(); ++w) {
    for (Word bits = facts[w]; bits != 0; bits &= bits - 1) {
      const Slot& s = slot_of_fact_[w * 64 + static_cast<std::size_t>(std::countr_zero(bits))];
      const Variable& v = variables_[s.variable];
      packed[v.word] |= s.code << v.shift;
    }
  }
}

void StatePacker::unpack(std::span<const Word> packed, std::span<Word> facts) const {
  std::fill(facts.begin(), facts.end(), Word{0});
  for (const Variable& v : variables_) {
    const Word mask = v.width == 0 ? 0 : (~Word{0} >> (64 - v.width));
    Word code = (packed[v.word] >> v.shift) & mask;
    if (v.has_none) {
      if (code == 0) continue;
      --code;
    }
    const FactId f = v.facts[code];
    facts[f >> 6] |= Word{1} << (f & 63);
  }
}

}  // namespace nesy::planner
