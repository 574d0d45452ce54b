#include "pddl/object_index.h"

namespace nesy::pddl {

ObjectIndex::ObjectIndex(const DomainIndex& domain, const Problem& problem) {
  const std::size_t n = domain.domain().constants.size() + problem.objects.size();
  objects_.reserve(n);
  types_.reserve(n);
  ids_.reserve(n);
  for (const TypedName& c : domain.domain().constants) add(domain, c);
  constant_count_ = objects_.size();
  for (const TypedName& o : problem.objects) add(domain, o);
}

void ObjectIndex::add(const DomainIndex& domain, const TypedName& declaration) {
  const auto [it, inserted] = ids_.try_emplace(declaration.name, static_cast<Id>(objects_.size()));
  if (!inserted) {
    duplicates_.emplace_back(&declaration, it->second);
    return;
  }
  const auto first = static_cast<std::uint32_t>(types_.size());
  for (const std::string& t : declaration.types) types_.push_back(domain.type(t));
  objects_.push_back(Object{&declaration, first, static_cast<std::uint32_t>(declaration.types.size())});
}

std::optional<ObjectIndex::Id> ObjectIndex::id(std::string_view name) const {
  const auto it = ids_.find(name);
  if (it == ids_.end()) return std::nullopt;
  return it->second;
}

DomainIndex::Types ObjectIndex::types(Id id) const {
  const Object& o = objects_[id];
  return DomainIndex::Types(types_.data() + o.first_type, o.type_count);
}

std::vector<std::string_view> ObjectIndex::names() const {
  std::vector<std::string_view> out;
  out.reserve(objects_.size());
  for (const Object& o : objects_) out.push_back(o.declaration->name);
  return out;
}

}  // namespace nesy::pddl
