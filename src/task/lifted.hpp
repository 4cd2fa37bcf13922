#pragma once
// The normalised lifted task: what the normaliser hands to the grounder. Everything is integer-coded
// (objects, predicates, variables), types are compiled into static unary "type predicates", quantifiers
// and disjunctions are gone from conditions (forall expanded, exists turned into extra variables,
// disjunctions split into copies or compiled into derived predicates), and every condition is a flat
// conjunction of literals.

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "artiplan/pddl/diagnostics.hpp"

namespace artiplan::task::detail {

using ObjectId = std::uint32_t;
using PredicateId = std::uint32_t;

/// A term: a variable (>= 0, an index into the owner's variable list) or an object (< 0, see constant_term).
using Term = std::int32_t;
inline Term constant_term(ObjectId object) {
  return -static_cast<Term>(object) - 1;
}
inline bool is_constant(Term term) {
  return term < 0;
}
inline ObjectId object_of(Term term) {
  return static_cast<ObjectId>(-term - 1);
}

enum class PredicateKind : std::uint8_t {
  fluent,    ///< changed by some action
  fixed,     ///< static: true exactly in the initial state
  derived,   ///< defined by axioms
  type,      ///< static unary predicate "object has type T" (a compiled type)
  equality,  ///< "=", evaluated at grounding time
  internal,  ///< grounder bookkeeping (action applicability, projections)
};

struct Predicate {
  std::string name;
  std::uint32_t arity = 0;
  PredicateKind kind = PredicateKind::fixed;
};

struct LiftedAtom {
  PredicateId predicate = 0;
  std::vector<Term> args;
  friend bool operator==(const LiftedAtom&, const LiftedAtom&) = default;
};

struct LiftedLiteral {
  LiftedAtom atom;
  bool positive = true;
  friend bool operator==(const LiftedLiteral&, const LiftedLiteral&) = default;
};

/// One conditional effect scheme: for every binding of `variables` (beyond the action's) that satisfies
/// `condition`, delete `del` and add `add`. An effect with no variables and no condition is unconditional.
struct LiftedEffect {
  std::vector<std::uint32_t> variables;  ///< forall variables (and existentials of the condition)
  std::vector<LiftedLiteral> condition;
  std::vector<LiftedAtom> add;
  std::vector<LiftedAtom> del;
};

/// A static numeric function term `(f t1 ... tn)` in a cost expression.
struct FunctionTerm {
  std::uint32_t function = 0;
  std::vector<Term> args;
  pddl::Location location;
};

struct LiftedCost {
  double constant = 0;
  std::vector<FunctionTerm> terms;  ///< summed with the constant
  pddl::Location location;
};

/// An action (or one disjunct copy of it). Variables 0..num_parameters-1 are the printed parameters,
/// num_parameters..num_bound-1 are existentials of the precondition, the rest belong to effects.
struct LiftedAction {
  std::string name;
  std::uint32_t num_parameters = 0;
  std::uint32_t num_bound = 0;
  std::vector<PredicateId> variable_types;  ///< a type predicate per variable
  std::vector<LiftedLiteral> precondition;
  std::vector<LiftedEffect> effects;
  LiftedCost cost;
  pddl::Location location;
};

/// `head(v0..v_{arity-1}) <- body`; variables beyond the arity are existentials of the body.
struct LiftedAxiom {
  PredicateId head = 0;
  std::uint32_t arity = 0;
  std::vector<PredicateId> variable_types;
  std::vector<LiftedLiteral> body;
  pddl::Location location;
};

struct GroundAtomHash {
  std::size_t operator()(const std::vector<std::uint32_t>& key) const noexcept {
    // Every element mixed through a full 64-bit multiply and the result finalised: small object ids in
    // similar tuples must not share buckets (a weak hash made the :init of 1000-joint tasks quadratic).
    std::uint64_t h = 0x9e3779b97f4a7c15ULL ^ key.size();
    for (std::uint32_t v : key) {
      h = (h ^ v) * 0xbf58476d1ce4e5b9ULL;
      h ^= h >> 31;
    }
    h = (h ^ (h >> 30)) * 0x94d049bb133111ebULL;
    return static_cast<std::size_t>(h ^ (h >> 31));
  }
};

struct LiftedTask {
  std::string domain_name;
  std::string problem_name;
  std::vector<std::string> objects;
  std::vector<Predicate> predicates;
  PredicateId equality = 0;
  /// Ground atoms true initially: fluent and static ones from :init, and every type fact.
  std::vector<LiftedAtom> init;
  std::vector<LiftedAction> actions;
  std::vector<LiftedAxiom> axioms;
  std::vector<LiftedLiteral> goal;  ///< ground literals (a complex goal is compiled into an axiom)
  /// Values of static numeric functions, keyed by {function, arg objects...}.
  std::unordered_map<std::vector<std::uint32_t>, double, GroundAtomHash> function_values;
  std::vector<std::string> function_names;
  bool use_costs = false;
  std::size_t compiled_disjunctions = 0;  ///< disjunctions turned into derived predicates
};

}  // namespace artiplan::task::detail
