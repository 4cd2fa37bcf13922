#pragma once
// What a domain declares, indexed for the checks: types with their hierarchy (a precomputed subtype
// matrix), predicates, functions, constants. Lookups take string_views without allocating.

#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "artiplan/pddl/ast.hpp"

namespace artiplan::pddl::detail {

/// Hash for unordered_map<std::string, ...> that also finds by string_view (no temporary strings).
struct NameHash {
  using is_transparent = void;
  std::size_t operator()(std::string_view name) const { return std::hash<std::string_view>{}(name); }
};
template <typename Value>
using NameMap = std::unordered_map<std::string, Value, NameHash, std::equal_to<>>;

class Symbols {
 public:
  /// Indexes `domain` (which must outlive this). Reports nothing: the domain checker reports duplicates.
  explicit Symbols(const Domain& domain);

  [[nodiscard]] bool has_type(std::string_view name) const { return type_index_.find(name) != type_index_.end(); }
  /// True when every type in `value` is a subtype of one in `wanted` (empty lists mean object).
  [[nodiscard]] bool fits(const std::vector<std::string>& value, const std::vector<std::string>& wanted) const;
  /// True when some object could have both types: a type in one list and one in the other share a subtype.
  [[nodiscard]] bool overlaps(const std::vector<std::string>& a, const std::vector<std::string>& b) const;
  [[nodiscard]] bool is_subtype(std::string_view sub, std::string_view super) const;
  /// True when some type is below both (possible once a type has several parents).
  [[nodiscard]] bool have_common_subtype(std::string_view a, std::string_view b) const;

  [[nodiscard]] const PredicateDeclaration* predicate(std::string_view name) const { return find(predicates_, name); }
  [[nodiscard]] const FunctionDeclaration* function(std::string_view name) const { return find(functions_, name); }
  [[nodiscard]] const TypedName* constant(std::string_view name) const { return find(constants_, name); }
  [[nodiscard]] bool is_derived(std::string_view name) const { return derived_.find(name) != derived_.end(); }

 private:
  template <typename T>
  static const T* find(const NameMap<const T*>& map, std::string_view name) {
    const auto it = map.find(name);
    return it == map.end() ? nullptr : it->second;
  }

  NameMap<std::uint32_t> type_index_;       // type name -> row of subtype_
  std::vector<std::vector<bool>> subtype_;  // subtype_[a][b]: a is b or below it (types are few)
  NameMap<const PredicateDeclaration*> predicates_;
  NameMap<const FunctionDeclaration*> functions_;
  NameMap<const TypedName*> constants_;
  NameMap<bool> derived_;
};

/// "t", or "(either a b)" for messages.
std::string type_string(const std::vector<std::string>& types);

}  // namespace artiplan::pddl::detail
