// Semantic checks of a domain: types, duplicates, declarations, then every action and derived predicate.
#include <algorithm>
#include <functional>
#include <unordered_map>
#include <unordered_set>

#include "checker.hpp"
#include "formula_checker.hpp"
#include "predicate_types.hpp"
#include "requirements.hpp"
#include "symbols.hpp"

namespace artiplan::pddl::detail {
namespace {

using TypeUse = std::function<void(const std::string& type, const Location& where)>;

void for_each_type_use(const std::vector<TypedName>& list, const TypeUse& use) {
  for (const TypedName& item : list) {
    for (const std::string& type : item.types) use(type, item.location);
  }
}

void for_each_type_use(const Condition& condition, const TypeUse& use) {
  for_each_type_use(condition.variables, use);
  for (const Condition& child : condition.children) for_each_type_use(child, use);
}

void for_each_type_use(const Effect& effect, const TypeUse& use) {
  for_each_type_use(effect.variables, use);
  if (effect.condition) for_each_type_use(*effect.condition, use);
  for (const Effect& child : effect.children) for_each_type_use(child, use);
}

// Types are declared in :types; a parent type named only after '-' there, or any type in a domain with no
// :types section at all, is sloppy but unambiguous: declare it under object with a warning. A type used
// in a parameter list of a domain that has a :types section is more likely a typo, which the checks report.
void declare_missing_types(Domain& domain, Diagnostics& diagnostics) {
  std::unordered_set<std::string> declared{"object"};
  for (const TypeDeclaration& type : domain.types) declared.insert(type.name);
  const bool has_types_section = !domain.types.empty();
  std::vector<TypeDeclaration> added;
  auto declare = [&](const std::string& type, const Location& where, const char* why) {
    if (!declared.insert(type).second) return;
    diagnostics.warning(where, "type '" + type + "' " + why + "; declaring it as a subtype of object");
    added.push_back(TypeDeclaration{type, {}, where});
  };
  for (const TypeDeclaration& type : domain.types) {
    for (const std::string& parent : type.parents)
      declare(parent, type.location, "is used as a parent but not declared");
  }
  if (!has_types_section) {
    const TypeUse use = [&](const std::string& type, const Location& where) {
      declare(type, where, "is used but the domain has no :types section");
    };
    for_each_type_use(domain.constants, use);
    for (const PredicateDeclaration& predicate : domain.predicates) for_each_type_use(predicate.parameters, use);
    for (const FunctionDeclaration& function : domain.functions) for_each_type_use(function.parameters, use);
    for (const Action& action : domain.actions) {
      for_each_type_use(action.parameters, use);
      for_each_type_use(action.precondition, use);
      for_each_type_use(action.effect, use);
    }
    for (const DerivedPredicate& derived : domain.derived_predicates) {
      for_each_type_use(derived.parameters, use);
      for_each_type_use(derived.body, use);
    }
  }
  domain.types.insert(domain.types.end(), added.begin(), added.end());
}

std::string parents_string(const std::vector<std::string>& parents) {
  return parents.empty() ? std::string("object") : type_string(parents);
}

// A type declared again: with the same parent it is a plain repeat; with another parent it gets both, as
// Fast Downward reads :types (an object of it belongs to every parent). The AST keeps one declaration per
// type, its parents the union of all (`object` dropped when there are others: it is implied).
void merge_repeated_types(Domain& domain, Diagnostics& diagnostics) {
  std::unordered_map<std::string, std::size_t> first;
  std::vector<TypeDeclaration> merged;
  merged.reserve(domain.types.size());
  for (TypeDeclaration& type : domain.types) {
    const auto [it, inserted] = first.emplace(type.name, merged.size());
    if (inserted) {
      merged.push_back(std::move(type));
      continue;
    }
    TypeDeclaration& kept = merged[it->second];
    auto without_object = [](std::vector<std::string> parents) {
      std::erase(parents, "object");
      return parents;
    };
    std::vector<std::string> union_of = without_object(kept.parents);
    for (const std::string& parent : without_object(type.parents)) {
      if (std::find(union_of.begin(), union_of.end(), parent) == union_of.end()) union_of.push_back(parent);
    }
    if (union_of == without_object(kept.parents) && union_of == without_object(type.parents)) {
      diagnostics.warning(type.location, "type '" + type.name + "' is declared twice (first at " + kept.location.str() +
                                             "), with the same parent");
    } else {
      diagnostics.warning(type.location, "type '" + type.name + "' is declared again, under '" +
                                             parents_string(type.parents) + "' (first at " + kept.location.str() +
                                             ", under '" + parents_string(kept.parents) +
                                             "'); it is a subtype of both, as Fast Downward reads it");
    }
    kept.parents = std::move(union_of);
  }
  domain.types = std::move(merged);
}

void check_type_declarations(const Domain& domain, Diagnostics& diagnostics) {
  std::unordered_map<std::string, const TypeDeclaration*> first;
  for (const TypeDeclaration& type : domain.types) {
    first.emplace(type.name, &type);
    if (type.name == "object" && !type.parents.empty()) {
      diagnostics.warning(type.location, "'object' is the root type; its parents are ignored");
    }
  }
  // Cycles: depth-first search, colouring types on the current path.
  std::unordered_map<std::string, int> state;  // 0 new, 1 on the path, 2 done
  std::function<bool(const TypeDeclaration&)> visit = [&](const TypeDeclaration& type) {
    int& mark = state[type.name];
    if (mark == 2) return false;
    if (mark == 1) return true;
    mark = 1;
    for (const std::string& parent : type.parents) {
      const auto it = first.find(parent);
      if (parent == "object" || it == first.end()) continue;
      if (visit(*it->second)) {
        state[type.name] = 2;
        return true;
      }
    }
    state[type.name] = 2;
    return false;
  };
  for (const TypeDeclaration& type : domain.types) {
    if (type.name == "object" || state[type.name] != 0) continue;
    if (visit(type)) diagnostics.error(type.location, "the type hierarchy has a cycle through '" + type.name + "'");
  }
}

template <typename T>
void check_unique(const std::vector<T>& items, const std::function<const std::string&(const T&)>& name_of,
                  const char* what, Diagnostics& diagnostics) {
  std::unordered_map<std::string, const T*> first;
  for (const T& item : items) {
    const auto [it, inserted] = first.emplace(name_of(item), &item);
    if (!inserted) {
      diagnostics.error(item.location, std::string("duplicate ") + what + " '" + name_of(item) +
                                           "' (first declared at " + it->second->location.str() + ")");
    }
  }
}

// A predicate declared twice with the same parameter types is a harmless repeat (dropped); with other
// parameters it is ambiguous, and the duplicate check reports it.
void merge_repeated_predicates(Domain& domain, Diagnostics& diagnostics) {
  std::unordered_map<std::string, std::size_t> first;
  std::vector<PredicateDeclaration> kept;
  kept.reserve(domain.predicates.size());
  auto same_signature = [](const PredicateDeclaration& a, const PredicateDeclaration& b) {
    if (a.parameters.size() != b.parameters.size()) return false;
    for (std::size_t i = 0; i < a.parameters.size(); ++i) {
      const std::vector<std::string>& x = a.parameters[i].types;
      const std::vector<std::string>& y = b.parameters[i].types;
      if (x != y && !(x.empty() && y == std::vector<std::string>{"object"}) &&
          !(y.empty() && x == std::vector<std::string>{"object"})) {
        return false;
      }
    }
    return true;
  };
  for (PredicateDeclaration& predicate : domain.predicates) {
    const auto [it, inserted] = first.emplace(predicate.name, kept.size());
    if (!inserted && same_signature(kept[it->second], predicate)) {
      diagnostics.warning(predicate.location, "predicate '" + predicate.name + "' is declared twice (first at " +
                                                  kept[it->second].location.str() +
                                                  "), identically; ignoring this one");
      continue;
    }
    kept.push_back(std::move(predicate));
  }
  domain.predicates = std::move(kept);
}

// A constant declared twice with the same type is a harmless repeat (dropped, as for problem objects);
// with another type the duplicate check reports it.
void drop_repeated_constants(Domain& domain, Diagnostics& diagnostics) {
  std::unordered_map<std::string, std::size_t> first;
  std::vector<TypedName> kept;
  kept.reserve(domain.constants.size());
  for (TypedName& constant : domain.constants) {
    const auto [it, inserted] = first.emplace(constant.name, kept.size());
    if (!inserted && kept[it->second].types == constant.types) {
      diagnostics.warning(constant.location, "constant '" + constant.name + "' is declared twice (first at " +
                                                 kept[it->second].location.str() +
                                                 "), with the same type; ignoring this one");
      continue;
    }
    kept.push_back(std::move(constant));
  }
  domain.constants = std::move(kept);
}

// A derived predicate missing from :predicates is declared from its head (unambiguous) with a warning.
void declare_missing_derived(Domain& domain, Diagnostics& diagnostics) {
  std::unordered_set<std::string> declared;
  for (const PredicateDeclaration& predicate : domain.predicates) declared.insert(predicate.name);
  for (const DerivedPredicate& derived : domain.derived_predicates) {
    if (!declared.insert(derived.predicate).second) continue;
    diagnostics.warning(derived.location, "derived predicate '" + derived.predicate +
                                              "' is not declared in :predicates; declaring it from this rule");
    domain.predicates.push_back(PredicateDeclaration{derived.predicate, derived.parameters, derived.location});
  }
}

void declare_total_cost_if_used(Domain& domain, Diagnostics& diagnostics) {
  for (const FunctionDeclaration& function : domain.functions) {
    if (function.name == "total-cost") return;
  }
  std::function<const Effect*(const Effect&)> find_increase = [&](const Effect& effect) -> const Effect* {
    if (effect.kind == Effect::Kind::increase) return &effect;
    for (const Effect& child : effect.children) {
      if (const Effect* found = find_increase(child)) return found;
    }
    return nullptr;
  };
  for (const Action& action : domain.actions) {
    if (const Effect* increase = find_increase(action.effect)) {
      diagnostics.warning(increase->location, "(total-cost) is increased but not declared in :functions; declaring it");
      domain.functions.push_back(FunctionDeclaration{"total-cost", {}, "number", increase->location});
      return;
    }
  }
}

}  // namespace

void check_domain(Domain& domain, Diagnostics& diagnostics) {
  check_requirement_names(domain.requirements, diagnostics);
  merge_repeated_types(domain, diagnostics);
  rewrite_predicate_types(domain, diagnostics);  // before undeclared types get declared under object
  declare_missing_types(domain, diagnostics);
  merge_repeated_predicates(domain, diagnostics);
  declare_missing_derived(domain, diagnostics);
  declare_total_cost_if_used(domain, diagnostics);
  check_type_declarations(domain, diagnostics);

  Features features;
  if (!domain.types.empty()) features.use(Features::typing, domain.types.front().location, ":types");
  drop_repeated_constants(domain, diagnostics);
  check_unique<TypedName>(
      domain.constants, [](const TypedName& c) -> const std::string& { return c.name; }, "constant", diagnostics);
  check_unique<PredicateDeclaration>(
      domain.predicates, [](const PredicateDeclaration& p) -> const std::string& { return p.name; }, "predicate",
      diagnostics);
  check_unique<FunctionDeclaration>(
      domain.functions, [](const FunctionDeclaration& f) -> const std::string& { return f.name; }, "function",
      diagnostics);
  check_unique<Action>(
      domain.actions, [](const Action& a) -> const std::string& { return a.name; }, "action", diagnostics);

  const Symbols symbols(domain);
  FormulaChecker checker(symbols, diagnostics, features, nullptr);
  for (const TypedName& constant : domain.constants) {
    if (!constant.types.empty()) features.use(Features::typing, constant.location, "- type");
    for (const std::string& type : constant.types) {
      if (!symbols.has_type(type)) {
        diagnostics.error(constant.location, "unknown type '" + type + "' for constant '" + constant.name + "'");
      }
    }
  }
  for (const PredicateDeclaration& predicate : domain.predicates) {
    if (predicate.name == "=") diagnostics.error(predicate.location, "'=' is built in and cannot be declared");
    if (symbols.function(predicate.name) != nullptr) {
      diagnostics.error(predicate.location, "'" + predicate.name + "' is declared both as a predicate and a function");
    }
    checker.variable_list(predicate.parameters, "parameter", true);
  }
  for (const FunctionDeclaration& function : domain.functions) {
    if (function.name == "total-cost" && !function.parameters.empty()) {
      diagnostics.error(function.location, "total-cost takes no arguments");
    }
    checker.variable_list(function.parameters, "parameter", true);
  }
  for (const Action& action : domain.actions) {
    checker.variable_list(action.parameters, "parameter");
    Scope scope;
    scope.push(action.parameters);
    checker.condition(action.precondition, scope);
    checker.effect(action.effect, scope);
  }
  for (const DerivedPredicate& derived : domain.derived_predicates) {
    features.use(Features::derived_predicates, derived.location, ":derived");
    checker.variable_list(derived.parameters, "parameter");
    const PredicateDeclaration* declaration = symbols.predicate(derived.predicate);
    if (declaration != nullptr && declaration->parameters.size() != derived.parameters.size()) {
      diagnostics.error(derived.location, "derived predicate '" + derived.predicate + "' is declared with " +
                                              std::to_string(declaration->parameters.size()) +
                                              " parameters, but this rule has " +
                                              std::to_string(derived.parameters.size()));
    }
    Scope scope;
    scope.push(derived.parameters);
    checker.condition(derived.body, scope);
  }

  if (domain.requirements.empty()) {
    diagnostics.warning(domain.location, "the domain has no :requirements section; assuming :strips");
  }
  warn_undeclared_requirements(domain.requirements, features, domain.location, diagnostics);
}

}  // namespace artiplan::pddl::detail
