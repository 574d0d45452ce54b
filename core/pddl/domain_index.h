#pragma once

#include <deque>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "pddl/ast.h"
#include "pddl/name_map.h"

namespace nesy::pddl {

// Name lookups and the type hierarchy of one domain, built once and shared by the
// checker, the plan validator and (later) the grounder. Holds views into `domain`, which
// must outlive it.
class DomainIndex {
 public:
  using TypeId = int;
  using Types = std::span<const TypeId>;
  static constexpr TypeId kObject = 0;

  // A predicate with its parameters' type ids resolved once.
  struct PredicateInfo {
    const PredicateDecl* decl = nullptr;
    std::uint32_t id = 0;  // position in the domain's :predicates
    std::vector<std::vector<TypeId>> param_types;
  };

  explicit DomainIndex(const Domain& domain);

  [[nodiscard]] const Domain& domain() const { return domain_; }
  [[nodiscard]] const PredicateDecl* predicate(std::string_view name) const;
  [[nodiscard]] const PredicateInfo* predicate_info(std::string_view name) const;
  [[nodiscard]] const Action* action(std::string_view name) const;
  [[nodiscard]] const TypedName* constant(std::string_view name) const;
  [[nodiscard]] const FunctionDecl* function(std::string_view name) const;

  // -1 when the type is unknown. Types used only as parents count as declared.
  [[nodiscard]] TypeId type(std::string_view name) const;
  [[nodiscard]] std::vector<TypeId> types(const std::vector<std::string>& names) const;
  [[nodiscard]] bool is_subtype(TypeId sub, TypeId super) const;
  // Whether something of type `have` (any of, for `either`) may stand where `want` is
  // required (any of). Unknown types (-1) are compatible with everything: they are
  // reported once where they are declared, not at every use.
  [[nodiscard]] bool compatible(Types have, Types want) const;
  [[nodiscard]] const std::string& type_name(TypeId id) const { return type_names_[static_cast<std::size_t>(id)]; }
  [[nodiscard]] bool has_type_cycle() const { return has_cycle_; }

  [[nodiscard]] std::vector<std::string_view> predicate_names() const;
  [[nodiscard]] std::vector<std::string_view> action_names() const;
  [[nodiscard]] std::vector<std::string_view> type_names() const;
  [[nodiscard]] std::vector<std::string_view> constant_names() const;

  // Whether some action adds the predicate (the others keep their :init value forever).
  [[nodiscard]] bool is_added_by_some_action(std::string_view predicate) const;

 private:
  const Domain& domain_;
  NameMap<PredicateInfo> predicates_;
  NameMap<const Action*> actions_;
  NameMap<const TypedName*> constants_;
  NameMap<const FunctionDecl*> functions_;
  std::deque<std::string> type_names_;  // a deque: type_ids_ keeps views into it while it grows
  NameMap<TypeId> type_ids_;
  std::vector<std::vector<bool>> ancestor_;  // ancestor_[t][u]: t is a subtype of u (reflexive)
  NameMap<bool> added_;
  bool has_cycle_ = false;
};

}  // namespace nesy::pddl
