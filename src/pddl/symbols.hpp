#pragma once
// What a domain declares, indexed for the checks: types with their hierarchy, predicates, functions,
// constants. Built once per check; lookups are hash-map finds.

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "artiplan/pddl/ast.hpp"

namespace artiplan::pddl::detail {

class Symbols {
 public:
  /// Indexes `domain` (which must outlive this). Reports nothing: the domain checker reports duplicates.
  explicit Symbols(const Domain& domain);

  [[nodiscard]] bool has_type(std::string_view name) const;
  /// True when every type in `value` is a subtype of one in `wanted` (empty lists mean object).
  [[nodiscard]] bool fits(const std::vector<std::string>& value, const std::vector<std::string>& wanted) const;
  /// True when some object could have both types: one list has a type related to one in the other.
  [[nodiscard]] bool overlaps(const std::vector<std::string>& a, const std::vector<std::string>& b) const;
  [[nodiscard]] bool is_subtype(std::string_view sub, std::string_view super) const;

  [[nodiscard]] const PredicateDeclaration* predicate(std::string_view name) const { return find(predicates_, name); }
  [[nodiscard]] const FunctionDeclaration* function(std::string_view name) const { return find(functions_, name); }
  [[nodiscard]] const TypedName* constant(std::string_view name) const { return find(constants_, name); }
  [[nodiscard]] bool is_derived(std::string_view name) const { return derived_.count(std::string(name)) != 0; }

 private:
  template <typename T>
  static const T* find(const std::unordered_map<std::string, const T*>& map, std::string_view name) {
    const auto it = map.find(std::string(name));
    return it == map.end() ? nullptr : it->second;
  }

  std::unordered_map<std::string, std::vector<std::string>> parents_;  // type -> direct parents
  std::unordered_map<std::string, const PredicateDeclaration*> predicates_;
  std::unordered_map<std::string, const FunctionDeclaration*> functions_;
  std::unordered_map<std::string, const TypedName*> constants_;
  std::unordered_map<std::string, bool> derived_;
};

/// "t", or "(either a b)" for messages.
std::string type_string(const std::vector<std::string>& types);

}  // namespace artiplan::pddl::detail
