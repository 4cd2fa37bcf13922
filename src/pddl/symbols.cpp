#include "symbols.hpp"

namespace artiplan::pddl::detail {

Symbols::Symbols(const Domain& domain) {
  parents_["object"] = {};
  for (const TypeDeclaration& type : domain.types) {
    if (type.name == "object") continue;  // `object` is the root whatever the file says
    std::vector<std::string>& parents = parents_[type.name];
    for (const std::string& parent : type.parents) {
      if (parent != type.name) parents.push_back(parent);
    }
  }
  for (const PredicateDeclaration& predicate : domain.predicates) predicates_.emplace(predicate.name, &predicate);
  for (const FunctionDeclaration& function : domain.functions) functions_.emplace(function.name, &function);
  for (const TypedName& constant : domain.constants) constants_.emplace(constant.name, &constant);
  for (const DerivedPredicate& derived : domain.derived_predicates) derived_.emplace(derived.predicate, true);
}

bool Symbols::has_type(std::string_view name) const { return parents_.count(std::string(name)) != 0; }

bool Symbols::is_subtype(std::string_view sub, std::string_view super) const {
  if (super == "object" || sub == super) return true;
  // Walk up the hierarchy; the step bound stops on cycles (which the domain checker reports).
  std::vector<std::string_view> frontier{sub};
  for (std::size_t steps = 0; !frontier.empty() && steps <= parents_.size() * 4 + 4; ++steps) {
    const std::string_view current = frontier.back();
    frontier.pop_back();
    const auto it = parents_.find(std::string(current));
    if (it == parents_.end()) continue;
    for (const std::string& parent : it->second) {
      if (parent == super) return true;
      frontier.push_back(parent);
    }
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
      if (is_subtype(x, y) || is_subtype(y, x)) return true;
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
