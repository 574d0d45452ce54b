#pragma once

// Packed states (one bit per fact) stored back to back in one pool, deduplicated by an
// open-addressing hash set of indices into that pool. A state is identified by its index.

#include <absl/container/flat_hash_set.h>

#include <cstdint>
#include <span>
#include <vector>

namespace nesy::planner {

using StateId = std::uint32_t;
using Word = std::uint64_t;

class StateRegistry {
 public:
  explicit StateRegistry(std::size_t facts);
  StateRegistry(const StateRegistry&) = delete;  // the index's functors point back here
  StateRegistry& operator=(const StateRegistry&) = delete;

  [[nodiscard]] std::size_t words() const { return words_; }
  [[nodiscard]] std::size_t size() const { return count_; }
  [[nodiscard]] std::span<const Word> state(StateId id) const { return {pool_.data() + id * words_, words_}; }

  // Returns the id of `state`, registering it if new (`inserted` tells which).
  StateId insert(std::span<const Word> state, bool& inserted);

  // Bytes held by the pool and the index (capacity, not size: what is really allocated).
  [[nodiscard]] std::size_t memory_bytes() const;

  static bool test(std::span<const Word> s, std::uint32_t fact) { return (s[fact >> 6] >> (fact & 63)) & 1; }
  static void set(std::span<Word> s, std::uint32_t fact) { s[fact >> 6] |= Word{1} << (fact & 63); }
  static void clear(std::span<Word> s, std::uint32_t fact) { s[fact >> 6] &= ~(Word{1} << (fact & 63)); }

 private:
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

  std::size_t words_;
  std::size_t count_ = 0;
  std::vector<Word> pool_;
  absl::flat_hash_set<StateId, Hash, Eq> index_;
};

}  // namespace nesy::planner
