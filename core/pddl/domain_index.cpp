#include "pddl/domain_index.h"

namespace nesy::pddl {
namespace {

template <class V>
std::vector<std::string_view> keys(const NameMap<V>& map) {
  std::vector<std::string_view> out;
  out.reserve(map.size());
  for (const auto& [k, v] : map) out.push_back(k);
  return out;
}

}  // namespace

DomainIndex::DomainIndex(const Domain& domain) : domain_(domain) {
  for (const Action& a : domain.actions) actions_.emplace(a.name, &a);
  for (const TypedName& c : domain.constants) constants_.emplace(c.name, &c);
  for (const FunctionDecl& f : domain.functions) functions_.emplace(f.name, &f);
  for (const Action& a : domain.actions) {
    for (const Literal& l : a.effect.literals) {
      if (!l.negated) added_.emplace(l.atom.predicate, true);
    }
  }

  // Types: "object" first, then each declared type and each parent named.
  const auto intern = [&](const std::string& name) {
    if (const auto it = type_ids_.find(name); it != type_ids_.end()) return it->second;
    type_names_.push_back(name);
    const TypeId id = static_cast<TypeId>(type_names_.size() - 1);
    type_ids_.emplace(type_names_.back(), id);
    return id;
  };
  intern("object");
  for (const TypedName& t : domain.types) {
    intern(t.name);
    for (const std::string& parent : t.types) intern(parent);
  }
  const std::size_t n = type_names_.size();
  std::vector<std::vector<TypeId>> parents(n);
  for (const TypedName& t : domain.types) {
    const TypeId id = type_ids_.at(t.name);
    if (id == kObject) continue;
    for (const std::string& parent : t.types) parents[static_cast<std::size_t>(id)].push_back(type_ids_.at(parent));
  }
  ancestor_.assign(n, std::vector<bool>(n, false));
  for (std::size_t t = 0; t < n; ++t) {
    // Walk up from t; everything is an object.
    std::vector<TypeId> stack{static_cast<TypeId>(t)};
    while (!stack.empty()) {
      const TypeId u = stack.back();
      stack.pop_back();
      if (ancestor_[t][static_cast<std::size_t>(u)]) continue;
      ancestor_[t][static_cast<std::size_t>(u)] = true;
      for (TypeId p : parents[static_cast<std::size_t>(u)]) {
        if (static_cast<std::size_t>(p) == t) has_cycle_ = true;
        stack.push_back(p);
      }
    }
    ancestor_[t][kObject] = true;
  }

  std::uint32_t next_id = 0;
  for (const PredicateDecl& p : domain.predicates) {
    PredicateInfo info{&p, next_id++, {}};
    for (const TypedName& param : p.params) info.param_types.push_back(types(param.types));
    predicates_.emplace(p.name, std::move(info));
  }
}

const PredicateDecl* DomainIndex::predicate(std::string_view name) const {
  const auto it = predicates_.find(name);
  return it == predicates_.end() ? nullptr : it->second.decl;
}

const DomainIndex::PredicateInfo* DomainIndex::predicate_info(std::string_view name) const {
  const auto it = predicates_.find(name);
  return it == predicates_.end() ? nullptr : &it->second;
}

const Action* DomainIndex::action(std::string_view name) const {
  const auto it = actions_.find(name);
  return it == actions_.end() ? nullptr : it->second;
}

const TypedName* DomainIndex::constant(std::string_view name) const {
  const auto it = constants_.find(name);
  return it == constants_.end() ? nullptr : it->second;
}

const FunctionDecl* DomainIndex::function(std::string_view name) const {
  const auto it = functions_.find(name);
  return it == functions_.end() ? nullptr : it->second;
}

DomainIndex::TypeId DomainIndex::type(std::string_view name) const {
  const auto it = type_ids_.find(name);
  return it == type_ids_.end() ? -1 : it->second;
}

std::vector<DomainIndex::TypeId> DomainIndex::types(const std::vector<std::string>& names) const {
  std::vector<TypeId> out;
  out.reserve(names.size());
  for (const std::string& n : names) out.push_back(type(n));
  return out;
}

bool DomainIndex::is_subtype(TypeId sub, TypeId super) const {
  if (sub < 0 || super < 0) return true;
  return ancestor_[static_cast<std::size_t>(sub)][static_cast<std::size_t>(super)];
}

bool DomainIndex::compatible(Types have, Types want) const {
  for (TypeId h : have) {
    for (TypeId w : want) {
      if (is_subtype(h, w)) return true;
    }
  }
  return have.empty() || want.empty();
}

std::vector<std::string_view> DomainIndex::predicate_names() const {
  return keys(predicates_);
}
std::vector<std::string_view> DomainIndex::action_names() const {
  return keys(actions_);
}
std::vector<std::string_view> DomainIndex::constant_names() const {
  return keys(constants_);
}
std::vector<std::string_view> DomainIndex::type_names() const {
  return std::vector<std::string_view>(type_names_.begin(), type_names_.end());
}

bool DomainIndex::is_added_by_some_action(std::string_view predicate) const {
  return added_.find(predicate) != added_.end();
}

}  // namespace nesy::pddl
