#pragma once
// Checks conditions, effects and atoms against the declarations: known predicates and functions, arities,
// bound variables, known constants/objects, argument types. Records which requirement-bearing constructs
// are used.

#include <string>
#include <unordered_map>
#include <vector>

#include "artiplan/pddl/ast.hpp"
#include "requirements.hpp"
#include "symbols.hpp"

namespace artiplan::pddl::detail {

/// The variables in scope: parameters, then the variables of each enclosing quantifier.
class Scope {
 public:
  void push(const std::vector<TypedName>& variables) { frames_.push_back(&variables); }
  void pop() { frames_.pop_back(); }
  [[nodiscard]] const TypedName* find(const std::string& name) const;

 private:
  std::vector<const std::vector<TypedName>*> frames_;
};

class FormulaChecker {
 public:
  /// `objects`: the problem's objects by name, or null in a domain (where only constants are known).
  FormulaChecker(const Symbols& symbols, Diagnostics& diagnostics, Features& features,
                 const NameMap<const TypedName*>* objects);

  void condition(const Condition& condition, Scope& scope);
  /// An atom with no variables in scope (an initial fact).
  void ground_atom(const Atom& atom);
  void effect(const Effect& effect, Scope& scope);
  /// Checks a variable list's types and duplicates (parameters, quantifiers). In a predicate or function
  /// declaration only the arity matters, so a repeated name there is just a warning.
  void variable_list(const std::vector<TypedName>& variables, const char* what, bool in_declaration = false);

 private:
  void atom(const Atom& atom, const Scope& scope, bool in_effect);
  void function_term(const Atom& term, const Scope& scope);
  /// Checks argument `index` of `owner` against the wanted types; reports undefined names.
  void argument(const Term& term, const Scope& scope, const std::vector<std::string>* wanted, std::size_t index,
                const std::string& owner);
  void arguments(const std::vector<Term>& terms, const Scope& scope, const std::vector<TypedName>& parameters,
                 const std::string& owner, const Location& where, const char* kind);

  const Symbols& symbols_;
  Diagnostics& diagnostics_;
  Features& features_;
  const NameMap<const TypedName*>* objects_;
};

}  // namespace artiplan::pddl::detail
