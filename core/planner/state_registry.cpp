#include "planner/state_registry.h"

#include <absl/hash/hash.h>

#include <algorithm>

namespace nesy::planner {
namespace {

std::size_t hash_words(std::span<const Word> s) {
  return absl::Hash<absl::Span<const Word>>{}(absl::MakeConstSpan(s.data(), s.size()));
}

}  // namespace

StateRegistry::StateRegistry(const Task& task)
    : packer_(task), packed_words_(packer_.packed_words()), scratch_(packed_words_), index_(0, Hash{this}, Eq{this}) {}

std::size_t StateRegistry::Hash::operator()(StateId id) const {
  return hash_words(registry->packed(id));
}
std::size_t StateRegistry::Hash::operator()(std::span<const Word> s) const {
  return hash_words(s);
}

bool StateRegistry::Eq::operator()(StateId a, std::span<const Word> s) const {
  const auto x = registry->packed(a);
  return std::equal(x.begin(), x.end(), s.begin());
}

StateId StateRegistry::insert(std::span<const Word> state, bool& inserted) {
  packer_.pack(state, scratch_);
  if (const auto it = index_.find(std::span<const Word>(scratch_)); it != index_.end()) {
    inserted = false;
    return *it;
  }
  const auto id = static_cast<StateId>(count_++);
  pool_.insert(pool_.end(), scratch_.begin(), scratch_.end());
  index_.insert(id);
  inserted = true;
  return id;
}

std::size_t StateRegistry::memory_bytes() const {
  return pool_.capacity() * sizeof(Word) + index_.capacity() * (sizeof(StateId) + 1);
}

}  // namespace nesy::planner
