#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "pddl/domain_index.h"

namespace nesy::pddl {

// The objects of a problem together with the domain's constants, each with a dense id
// and its type ids. Holds views into the domain and the problem, which must outlive it.
class ObjectIndex {
 public:
  using Id = std::uint32_t;

  ObjectIndex(const DomainIndex& domain, const Problem& problem);

  [[nodiscard]] std::optional<Id> id(std::string_view name) const;
  [[nodiscard]] DomainIndex::Types types(Id id) const;
  [[nodiscard]] const TypedName& declaration(Id id) const { return *objects_[id].declaration; }
  [[nodiscard]] std::size_t size() const { return objects_.size(); }
  [[nodiscard]] bool is_constant(Id id) const { return id < constant_count_; }
  [[nodiscard]] std::vector<std::string_view> names() const;

  // Second declarations of a name, each with the first (which is the one kept).
  [[nodiscard]] const std::vector<std::pair<const TypedName*, Id>>& duplicates() const { return duplicates_; }

 private:
  struct Object {
    const TypedName* declaration;
    std::uint32_t first_type;
    std::uint32_t type_count;
  };
  void add(const DomainIndex& domain, const TypedName& declaration);

  std::vector<Object> objects_;
  std::vector<DomainIndex::TypeId> types_;  // all objects' type ids, back to back
  NameMap<Id> ids_;
  std::size_t constant_count_ = 0;
  std::vector<std::pair<const TypedName*, Id>> duplicates_;
};

}  // namespace nesy::pddl
