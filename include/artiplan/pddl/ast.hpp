#pragma once
// The PDDL abstract syntax tree: what the files say, with a source location on every node.
// All names are stored lower-case (PDDL is case-insensitive); variables keep their leading '?'.
// Equality (operator==) compares meaning, never locations (see Location).

#include <optional>
#include <string>
#include <vector>

#include "artiplan/pddl/diagnostics.hpp"

namespace artiplan::pddl {

/// A name with where it was written.
struct Name {
  std::string text;
  Location location;
  friend bool operator==(const Name&, const Name&) = default;
};

/// A variable, constant or object with its type. `types` holds one name, several for `(either a b)`,
/// or is empty in an untyped list (meaning `object`).
struct TypedName {
  std::string name;
  std::vector<std::string> types;
  Location location;
  friend bool operator==(const TypedName&, const TypedName&) = default;
};

/// A term in an atom: a variable (name starts with '?') or a constant/object.
struct Term {
  std::string name;
  Location location;
  [[nodiscard]] bool is_variable() const { return !name.empty() && name.front() == '?'; }
  friend bool operator==(const Term&, const Term&) = default;
};

/// `(pred t1 ... tn)`; equality is the predicate "=".
struct Atom {
  std::string predicate;
  std::vector<Term> arguments;
  Location location;
  friend bool operator==(const Atom&, const Atom&) = default;
};

/// A goal description (precondition, goal, effect condition, axiom body).
struct Condition {
  enum class Kind {
    atom,    ///< `atom`
    negation,///< `(not child0)`
    conjunction,  ///< `(and children...)`; an empty conjunction is "true" (`()` too)
    disjunction,  ///< `(or children...)`; an empty disjunction is "false"
    implication,  ///< `(imply child0 child1)`
    exists,       ///< `(exists (variables) child0)`
    forall,       ///< `(forall (variables) child0)`
  };
  Kind kind = Kind::conjunction;
  Atom atom;                          ///< for Kind::atom
  std::vector<Condition> children;    ///< sub-conditions
  std::vector<TypedName> variables;   ///< for the quantifiers
  Location location;
  friend bool operator==(const Condition&, const Condition&) = default;
};

/// A numeric expression, as far as action costs need them: a number or a function term `(f t1 ... tn)`.
struct NumericExpression {
  enum class Kind { number, function };
  Kind kind = Kind::number;
  double number = 0;
  Atom function;  ///< for Kind::function; `predicate` holds the function name
  Location location;
  friend bool operator==(const NumericExpression&, const NumericExpression&) = default;
};

/// An effect.
struct Effect {
  enum class Kind {
    add,          ///< `atom`
    del,          ///< `(not atom)`
    conjunction,  ///< `(and children...)`
    forall,       ///< `(forall (variables) child0)`
    when,         ///< `(when condition child0)`
    increase,     ///< `(increase (total-cost) value)`; the fluent is in `atom`
  };
  Kind kind = Kind::conjunction;
  Atom atom;                        ///< for add/del; the fluent term for increase
  std::vector<Effect> children;     ///< sub-effects
  std::vector<TypedName> variables; ///< for forall
  std::optional<Condition> condition;       ///< for when
  std::optional<NumericExpression> value;   ///< for increase
  Location location;
  friend bool operator==(const Effect&, const Effect&) = default;
};

/// A type declaration `name - parent`; `parents` has several entries for `(either ...)`, none for a
/// top-level type (a subtype of `object`).
struct TypeDeclaration {
  std::string name;
  std::vector<std::string> parents;
  Location location;
  friend bool operator==(const TypeDeclaration&, const TypeDeclaration&) = default;
};

/// A predicate or function declaration.
struct PredicateDeclaration {
  std::string name;
  std::vector<TypedName> parameters;
  Location location;
  friend bool operator==(const PredicateDeclaration&, const PredicateDeclaration&) = default;
};

struct FunctionDeclaration {
  std::string name;
  std::vector<TypedName> parameters;
  std::string type = "number";  ///< result type as written (`number`, or an object type for object fluents)
  Location location;
  friend bool operator==(const FunctionDeclaration&, const FunctionDeclaration&) = default;
};

struct Action {
  std::string name;
  std::vector<TypedName> parameters;
  Condition precondition;  ///< an empty conjunction when the action has none
  Effect effect;           ///< an empty conjunction when the action has none
  Location location;
  friend bool operator==(const Action&, const Action&) = default;
};

/// `(:derived (head ?x - t ...) body)`: the head's arguments are its (typed) parameters.
struct DerivedPredicate {
  std::string predicate;
  std::vector<TypedName> parameters;
  Condition body;
  Location location;
  friend bool operator==(const DerivedPredicate&, const DerivedPredicate&) = default;
};

struct Domain {
  std::string name;
  std::vector<Name> requirements;  ///< as written, e.g. ":strips", ":typing"
  std::vector<TypeDeclaration> types;
  std::vector<TypedName> constants;
  std::vector<PredicateDeclaration> predicates;
  std::vector<FunctionDeclaration> functions;
  std::vector<Action> actions;
  std::vector<DerivedPredicate> derived_predicates;
  Location location;
  friend bool operator==(const Domain&, const Domain&) = default;
};

/// An initial numeric value `(= (f o1 ... on) number)`.
struct NumericFact {
  Atom function;
  double value = 0;
  Location location;
  friend bool operator==(const NumericFact&, const NumericFact&) = default;
};

struct Metric {
  bool minimize = true;
  NumericExpression expression;  ///< `(total-cost)` in the supported fragment
  Location location;
  friend bool operator==(const Metric&, const Metric&) = default;
};

struct Problem {
  std::string name;
  std::string domain_name;
  Location domain_name_location;
  std::vector<Name> requirements;
  std::vector<TypedName> objects;
  std::vector<Atom> init;             ///< ground atoms true initially
  std::vector<NumericFact> numeric_init;
  Condition goal;
  std::optional<Metric> metric;
  Location location;
  friend bool operator==(const Problem&, const Problem&) = default;
};

}  // namespace artiplan::pddl
