#pragma once

// Packed states (StatePacker's compact encoding) stored back to back in one pool,
// deduplicated by an open-addressing hash set of indices into that pool. A state is
// identified by its index; callers see one bit per fact.

#include <absl/container/flat_hash_set.h>

#include <cstdint>
#include <span>
#include <vector>

#include "planner/state_packer.h"

namespace nesy::planner {

using StateId = std::uint32_t;

class StateRegistry {
 public:
  explicit StateRegistry(const Task& task);
  StateRegistry(const StateRegistry&) = delete;  // the index's functors point back here
  StateRegistry& operator=(const StateRegistry&) = delete;

  // Words of a one-bit-per-fact state, what insert() takes and get() fills.
  [[nodiscard]] std::size_t words() const { return packer_.fact_words(); }
  [[nodiscard]] const StatePacker& packer() const { return packer_; }
  [[nodiscard]] std::size_t size() const { return count_; }

  // Returns the id of `state`, registering it if new (`inserted` tells which).
  StateId insert(std::span<const Word> state, bool& inserted);
  // The state with id `id`, one bit per fact, into `out` (words() long).
  void get(StateId id, std::span<Word> out) const { packer_.unpack(packed(id), out); }

  // Bytes held by the pool and the index (capacity, not size: what is really allocated).
  [[nodiscard]] std::size_t memory_bytes() const;

  static bool test(std::span<const Word> s, std::uint32_t fact) { return (s[fact >> 6] >> (fact & 63)) & 1; }
  static void set(std::span<Word> s, std::uint32_t fact) { s[fact >> 6] |= Word{1} << (fact & 63); }
  static void clear(std::span<Word> s, std::uint32_t fact) { s[fact >> 6] &= ~(Word{1} << (fact & 63)); }

 private:
  [[nodiscard]] std::span<const Word> packed(StateId id) const {
    return {pool_.data() + id * packed_words_, packed_words_};
  }

  struct Hash {
    const StateRegistry* registry;
    using is_transparent = void;
    std::size_t operator()(StateId id) const;
    std::size_t operator()(std::span<const Word> s) const;
  };
  struct Eq {
    const StateRegistry* registry;
    using is_transparent = void;
    bool operator()(StateId a, StateId b) const { return a == b; }
    bool operator()(StateId a, std::span<const Word> s) const;
    bool operator()(std::span<const Word> s, StateId a) const { return (*this)(a, s); }
  };

  StatePacker packer_;
  std::size_t packed_words_;
  std::size_t count_ = 0;
  std::vector<Word> pool_;
  std::vector<Word> scratch_;  // the packed form of the state being inserted
  absl::flat_hash_set<StateId, Hash, Eq> index_;
};

}  // namespace nesy::planner
