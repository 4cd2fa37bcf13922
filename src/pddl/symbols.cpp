#include "symbols.hpp"

namespace artiplan::pddl::detail {

Symbols::Symbols(const Domain& domain) {
  std::vector<std::vector<std::uint32_t>> parents;
  auto index_of = [&](const std::string& name) {
    const auto [it, inserted] = type_index_.emplace(name, static_cast<std::uint32_t>(parents.size()));
    if (inserted) parents.emplace_back();
    return it->second;
  };
  index_of("object");
  for (const TypeDeclaration& type : domain.types) index_of(type.name);
  for (const TypeDeclaration& type : domain.types) {
    if (type.name == "object") continue;  // `object` is the root whatever the file says
    const std::uint32_t child = index_of(type.name);
    for (const std::string& parent : type.parents) {
      if (parent != type.name && has_type(parent)) parents[child].push_back(type_index_.find(parent)->second);
    }
  }
  // Transitive closure by walking up from each type; the visited row also stops cycles.
  const std::size_t count = parents.size();
  subtype_.assign(count, std::vector<bool>(count, false));
  for (std::size_t type = 0; type < count; ++type) {
    std::vector<bool>& row = subtype_[type];
    std::vector<std::uint32_t> frontier{static_cast<std::uint32_t>(type)};
    row[type] = true;
    row[0] = true;  // everything is an object
    while (!frontier.empty()) {
      const std::uint32_t current = frontier.back();
      frontier.pop_back();
      for (std::uint32_t parent : parents[current]) {
        if (!row[parent]) {
          row[parent] = true;
          frontier.push_back(parent);
        }
      }
    }
  }
  for (const PredicateDeclaration& predicate : domain.predicates) predicates_.emplace(predicate.name, &predicate);
  for (const FunctionDeclaration& function : domain.functions) functions_.emplace(function.name, &function);
  for (const TypedName& constant : domain.constants) constants_.emplace(constant.name, &constant);
  for (const DerivedPredicate& derived : domain.derived_predicates) derived_.emplace(derived.predicate, true);
}

bool Symbols::is_subtype(std::string_view sub, std::string_view super) const {
  if (super == "object" || sub == super) return true;
  const auto sub_it = type_index_.find(sub);
  const auto super_it = type_index_.find(super);
  if (sub_it == type_index_.end() || super_it == type_index_.end()) return false;
  return subtype_[sub_it->second][super_it->second];
}

bool Symbols::have_common_subtype(std::string_view a, std::string_view b) const {
  // With several parents per type (a type declared twice), unrelated types can share a subtype.
  const auto a_it = type_index_.find(a);
  const auto b_it = type_index_.find(b);
  if (a_it == type_index_.end() || b_it == type_index_.end()) return false;
  for (const std::vector<bool>& row : subtype_) {
    if (row[a_it->second] && row[b_it->second]) return true;
  }
  return false;
}

bool Symbols::fits(const std::vector<std::string>& value, const std::vector<std::string>& wanted) const {
  if (wanted.empty()) return true;
  auto fits_one = [&](std::string_view type) {
    for (const std::string& w : wanted) {
      if (is_subtype(type, w)) return true;
    }
    return false;
  };
  if (value.empty()) return fits_one("object");
  for (const std::string& v : value) {
    if (!fits_one(v)) return false;
  }
  return true;
}

bool Symbols::overlaps(const std::vector<std::string>& a, const std::vector<std::string>& b) const {
  if (a.empty() || b.empty()) return true;
  for (const std::string& x : a) {
    for (const std::string& y : b) {
      if (is_subtype(x, y) || is_subtype(y, x) || have_common_subtype(x, y)) return true;
    }
  }
  return false;
}

std::string type_string(const std::vector<std::string>& types) {
  if (types.empty()) return "object";
  if (types.size() == 1) return types.front();
  std::string out = "(either";
  for (const std::string& type : types) out += " " + type;
  return out + ")";
}

}  // namespace artiplan::pddl::detail
