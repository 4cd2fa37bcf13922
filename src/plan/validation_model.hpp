#pragma once
// The lifted task in a form that is quick to evaluate: names resolved to ids, variables to slots of a
// binding array, and the conjuncts under each quantifier sorted by the first moment they can be checked
// (so that enumerating (forall (?j - joint ?a ?b - angle) (when (and (affected ?j ...) ...) ...)) prunes
// on ?j before it tries any angle). Still lifted: nothing here is grounded.

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "artiplan/pddl/ast.hpp"
#include "plan/ground_atom_table.hpp"
#include "plan/object_universe.hpp"

namespace artiplan::plan::detail {

using Slot = std::uint32_t;
inline constexpr ObjectId unbound = UINT32_MAX;

/// An object id, or a variable's slot in the binding array.
struct Term {
  std::uint32_t value = 0;
  bool variable = false;
};

struct CompiledAtom {
  std::uint32_t predicate = 0;  ///< predicate or function id (unused for equality)
  bool equality = false;
  std::vector<Term> arguments;
};

struct QuantifiedVariable {
  Slot slot = 0;
  std::vector<ObjectId> domain;  ///< the objects of the variable's type
  std::string type;              ///< as written, for messages: "block", "(either a b)", "" (untyped)
};

struct CondNode;

/// Variables to enumerate, with `filters` (conjuncts that must hold) ordered by level: filter i can be
/// checked once the first `level_begin`-th variables are bound. level_begin[d] is the first filter of
/// level d (d = 0..variables.size()), level_begin.back() == filters.size().
struct Quantifier {
  std::vector<QuantifiedVariable> variables;
  std::vector<CondNode> filters;
  std::vector<std::uint32_t> level_begin;
};

struct CondNode {
  enum class Kind { atom, negation, conjunction, disjunction, implication, exists, forall };
  Kind kind = Kind::conjunction;
  CompiledAtom atom;              ///< atom
  std::vector<CondNode> children; ///< negation: 1; implication: 2; forall: the leaf that must hold (1)
  Quantifier quantifier;          ///< exists: holds when some binding passes the filters; forall: every
                                  ///< binding that passes the filters satisfies children[0]
};

struct NumericValue {
  bool is_number = true;
  double number = 0;
  CompiledAtom function;
};

struct EffNode {
  enum class Kind { add, del, conjunction, forall, when, increase };
  Kind kind = Kind::conjunction;
  CompiledAtom atom;                ///< add/del
  std::vector<EffNode> children;    ///< conjunction: all; forall/when: 1
  Quantifier quantifier;            ///< forall: variables and hoisted when-conditions; when: its condition
                                    ///< as level-0 filters
  NumericValue value;               ///< increase (of total-cost)
};

/// Names for printing: a slot's variable name.
using SlotNames = std::vector<std::string>;

struct CompiledAction {
  std::string name;
  std::vector<pddl::TypedName> parameters;  ///< as declared (slots 0..n-1)
  CondNode precondition;
  EffNode effect;
  SlotNames slot_names;
};

struct CompiledRule {
  std::uint32_t head = 0;  ///< derived predicate id
  Quantifier body;         ///< head parameters as variables (slots 0..n-1), the body's conjuncts as filters
  SlotNames slot_names;
};

struct PredicateInfo {
  std::string name;
  int arity = -1;  ///< -1 when undeclared
  bool derived = false;
  std::uint32_t stratum = 0;
};

/// The validator's own model of the lifted task (the search side's compiled task is another thing: grounded and
/// packed, in src/search/compiled_task.hpp).
struct ValidationModel {
  std::optional<ObjectUniverse> objects;
  std::vector<PredicateInfo> predicates;
  std::unordered_map<std::string, std::uint32_t> predicate_ids;
  std::vector<CompiledAction> actions;
  std::unordered_map<std::string, std::uint32_t> action_ids;
  std::vector<CompiledRule> rules;       ///< sorted by the stratum of their head
  std::uint32_t strata = 0;
  CondNode goal;
  SlotNames goal_slot_names;
  std::size_t max_slots = 0;

  // Initial state and numeric facts (function ids in their own table).
  std::vector<std::pair<std::uint32_t, std::vector<ObjectId>>> init;
  std::vector<std::string> function_names;
  std::unordered_map<std::string, std::uint32_t> function_ids;
  GroundAtomTable fluents;
  std::vector<double> fluent_values;  ///< by fluent id
  bool has_metric = false;
  double initial_total_cost = 0;
};

struct CompileError {
  bool unsupported = false;
  std::string message;
};

/// Compiles the lifted task; returns false with `error` filled when it cannot be evaluated.
bool compile_validation_model(const pddl::Domain& domain, const pddl::Problem& problem, ValidationModel& task,
                              CompileError& error);

}  // namespace artiplan::plan::detail
