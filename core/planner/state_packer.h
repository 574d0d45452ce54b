#pragma once

// The compact state encoding: facts that the domain's invariants make mutually exclusive
// share one multi-valued variable (Fast Downward's finite-domain representation), so a
// block's place among 12 possibilities takes 4 bits instead of 12. The search works on
// one-bit-per-fact states (what heuristics and the successor generator read) and stores
// them packed.

#include <cstdint>
#include <span>
#include <vector>

#include "planner/task.h"

namespace nesy::planner {

using Word = std::uint64_t;

class StatePacker {
 public:
  explicit StatePacker(const Task& task);

  [[nodiscard]] std::size_t fact_words() const { return fact_words_; }  // one bit per fact
  [[nodiscard]] std::size_t packed_words() const { return packed_words_; }
  [[nodiscard]] std::size_t variables() const { return variables_.size(); }
  [[nodiscard]] std::size_t packed_bits() const { return packed_bits_; }

  // `facts` must satisfy the task's groups (at most one true fact of each), as every
  // reachable state does.
  void pack(std::span<const Word> facts, std::span<Word> packed) const;
  void unpack(std::span<const Word> packed, std::span<Word> facts) const;

 private:
  struct Variable {
    std::vector<FactId> facts;  // value v (after the "none" value when there is one)
    bool has_none = true;       // none of `facts` may hold
    std::uint32_t word = 0, shift = 0, width = 0;
  };
  struct Slot {
    std::uint32_t variable = 0;
    Word code = 0;  // the variable's value when this fact holds
  };

  std::vector<Variable> variables_;
  std::vector<Slot> slot_of_fact_;
  std::size_t fact_words_ = 1;
  std::size_t packed_words_ = 1;
  std::size_t packed_bits_ = 0;
};

}  // namespace nesy::planner
