#include "formula_checker.hpp"

#include <unordered_set>

namespace artiplan::pddl::detail {

const TypedName* Scope::find(const std::string& name) const {
  for (auto frame = frames_.rbegin(); frame != frames_.rend(); ++frame) {  // innermost binding wins
    for (const TypedName& variable : **frame) {
      if (variable.name == name) return &variable;
    }
  }
  return nullptr;
}

FormulaChecker::FormulaChecker(const Symbols& symbols, Diagnostics& diagnostics, Features& features,
                               const NameMap<const TypedName*>* objects)
    : symbols_(symbols), diagnostics_(diagnostics), features_(features), objects_(objects) {}

void FormulaChecker::variable_list(const std::vector<TypedName>& variables, const char* what, bool in_declaration) {
  for (std::size_t i = 0; i < variables.size(); ++i) {
    const TypedName& variable = variables[i];
    for (std::size_t j = 0; j < i; ++j) {
      if (variables[j].name == variable.name) {
        const std::string message = std::string("duplicate ") + what + " '" + variable.name + "' (first declared at " +
                                    variables[j].location.str() + ")";
        if (in_declaration) {
          diagnostics_.warning(variable.location, message);
        } else {
          diagnostics_.error(variable.location, message);
        }
        break;
      }
    }
    if (!variable.types.empty()) features_.use(Features::typing, variable.location, "- type");
    for (const std::string& type : variable.types) {
      if (!symbols_.has_type(type)) {
        diagnostics_.error(variable.location, "unknown type '" + type + "' for " + what + " '" + variable.name + "'");
      }
    }
  }
}

void FormulaChecker::condition(const Condition& condition, Scope& scope) {
  switch (condition.kind) {
    case Condition::Kind::atom:
      atom(condition.atom, scope, false);
      return;
    case Condition::Kind::negation:
      if (condition.children.front().kind == Condition::Kind::atom) {
        if (condition.children.front().atom.predicate != "=") {
          features_.use(Features::negative_preconditions, condition.location, "not");
        }
      } else {
        features_.use(Features::disjunctive_preconditions, condition.location, "not (of a compound formula)");
      }
      break;
    case Condition::Kind::conjunction:
      break;
    case Condition::Kind::disjunction:
      features_.use(Features::disjunctive_preconditions, condition.location, "or");
      break;
    case Condition::Kind::implication:
      features_.use(Features::disjunctive_preconditions, condition.location, "imply");
      break;
    case Condition::Kind::exists:
    case Condition::Kind::forall: {
      const bool exists = condition.kind == Condition::Kind::exists;
      features_.use(exists ? Features::existential_preconditions : Features::universal_preconditions,
                    condition.location, exists ? "exists" : "forall");
      variable_list(condition.variables, "quantified variable");
      scope.push(condition.variables);
      for (const Condition& child : condition.children) this->condition(child, scope);
      scope.pop();
      return;
    }
  }
  for (const Condition& child : condition.children) this->condition(child, scope);
}

void FormulaChecker::effect(const Effect& effect, Scope& scope) {
  switch (effect.kind) {
    case Effect::Kind::add:
    case Effect::Kind::del:
      atom(effect.atom, scope, true);
      return;
    case Effect::Kind::conjunction:
      break;
    case Effect::Kind::forall:
      features_.use(Features::conditional_effects, effect.location, "forall");
      variable_list(effect.variables, "quantified variable");
      scope.push(effect.variables);
      for (const Effect& child : effect.children) this->effect(child, scope);
      scope.pop();
      return;
    case Effect::Kind::when:
      features_.use(Features::conditional_effects, effect.location, "when");
      if (effect.condition) condition(*effect.condition, scope);
      break;
    case Effect::Kind::increase:
      features_.use(Features::action_costs, effect.location, "increase");
      function_term(effect.atom, scope);
      if (effect.value && effect.value->kind == NumericExpression::Kind::function) {
        if (effect.value->function.predicate == "total-cost") {
          diagnostics_.error(effect.value->location, "(total-cost) cannot be used as a cost value");
        } else {
          function_term(effect.value->function, scope);
        }
      } else if (effect.value && effect.value->number < 0) {
        diagnostics_.error(effect.value->location, "action costs must not be negative");
      }
      return;
  }
  for (const Effect& child : effect.children) this->effect(child, scope);
}

void FormulaChecker::ground_atom(const Atom& atom) {
  const Scope no_variables;
  this->atom(atom, no_variables, false);
}

void FormulaChecker::atom(const Atom& atom, const Scope& scope, bool in_effect) {
  if (atom.predicate == "=") {
    if (in_effect) {
      diagnostics_.error(atom.location, "'=' cannot be an effect");
      return;
    }
    features_.use(Features::equality, atom.location, "=");
    if (atom.arguments.size() != 2) {
      diagnostics_.error(atom.location, "'=' takes 2 arguments, given " + std::to_string(atom.arguments.size()));
    }
    for (std::size_t i = 0; i < atom.arguments.size(); ++i) argument(atom.arguments[i], scope, nullptr, i, "=");
    return;
  }
  const PredicateDeclaration* declaration = symbols_.predicate(atom.predicate);
  if (declaration == nullptr) {
    if (symbols_.function(atom.predicate) != nullptr) {
      diagnostics_.error(atom.location, "'" + atom.predicate + "' is a function, not a predicate");
    } else {
      std::string message = "unknown predicate '" + atom.predicate + "'";
      if (symbols_.has_type(atom.predicate)) {
        message += " ('" + atom.predicate +
                   "' is a type; a type used as a unary predicate is not supported: "
                   "give the variable that type instead)";
      }
      diagnostics_.error(atom.location, std::move(message));
    }
    for (std::size_t i = 0; i < atom.arguments.size(); ++i)
      argument(atom.arguments[i], scope, nullptr, i, atom.predicate);
    return;
  }
  if (in_effect && symbols_.is_derived(atom.predicate)) {
    diagnostics_.error(atom.location, "derived predicate '" + atom.predicate + "' cannot be changed by an effect");
  }
  arguments(atom.arguments, scope, declaration->parameters, atom.predicate, atom.location, "predicate");
}

void FormulaChecker::function_term(const Atom& term, const Scope& scope) {
  const FunctionDeclaration* declaration = symbols_.function(term.predicate);
  if (declaration == nullptr) {
    if (term.predicate == "total-cost" && term.arguments.empty()) {
      return;  // reported once by the domain checker, which declares it
    }
    diagnostics_.error(term.location, "unknown function '" + term.predicate + "'");
    return;
  }
  arguments(term.arguments, scope, declaration->parameters, term.predicate, term.location, "function");
}

void FormulaChecker::arguments(const std::vector<Term>& terms, const Scope& scope,
                               const std::vector<TypedName>& parameters, const std::string& owner,
                               const Location& where, const char* kind) {
  if (terms.size() != parameters.size()) {
    diagnostics_.error(where, std::string(kind) + " '" + owner + "' takes " + std::to_string(parameters.size()) +
                                  (parameters.size() == 1 ? " argument" : " arguments") + ", given " +
                                  std::to_string(terms.size()));
  }
  for (std::size_t i = 0; i < terms.size(); ++i) {
    argument(terms[i], scope, i < parameters.size() ? &parameters[i].types : nullptr, i, owner);
  }
}

void FormulaChecker::argument(const Term& term, const Scope& scope, const std::vector<std::string>* wanted,
                              std::size_t index, const std::string& owner) {
  // Built only for a message: this runs for every argument of every initial fact.
  auto position = [&] { return "argument " + std::to_string(index + 1) + " of '" + owner + "'"; };
  if (term.is_variable()) {
    const TypedName* variable = scope.find(term.name);
    if (variable == nullptr) {
      diagnostics_.error(term.location,
                         "undefined variable '" + term.name + "' (not bound by the parameters or a quantifier)");
      return;
    }
    if (wanted != nullptr && !symbols_.overlaps(variable->types, *wanted)) {
      diagnostics_.error(term.location, "type mismatch: " + position() + " must be of type '" + type_string(*wanted) +
                                            "', but '" + term.name + "' is declared as '" +
                                            type_string(variable->types) + "'");
    }
    return;
  }
  const TypedName* object = symbols_.constant(term.name);
  if (object == nullptr && objects_ != nullptr) {
    const auto it = objects_->find(term.name);
    if (it != objects_->end()) object = it->second;
  }
  if (object == nullptr) {
    diagnostics_.error(term.location, std::string(objects_ != nullptr ? "undefined object '" : "undefined constant '") +
                                          term.name + "'");
    return;
  }
  if (wanted != nullptr && !symbols_.fits(object->types, *wanted)) {
    diagnostics_.error(term.location, "type mismatch: " + position() + " must be of type '" + type_string(*wanted) +
                                          "', but '" + term.name + "' is of type '" + type_string(object->types) + "'");
  }
}

}  // namespace artiplan::pddl::detail
