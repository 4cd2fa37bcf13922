#pragma once
// The lifted plan validator: checks a plan against the lifted domain and problem directly (substituting
// arguments into the actions and evaluating conditions and effects on sets of ground atoms). It shares no
// code with the grounder or the search, so that it can catch their bugs.
//
// Semantics: full ADL preconditions and goals (and/or/not/imply/exists/forall over typed objects and
// constants, equality), derived predicates (stratified fixpoint of the :derived rules on every state),
// effects with nested forall and when whose conditions are all evaluated on the state before the action,
// deletes applied before adds (an atom both added and deleted stays true), and action costs
// (`(increase (total-cost) ...)` with the problem's numeric init when the problem has a metric, 1 a step
// otherwise).

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "artiplan/pddl/ast.hpp"
#include "artiplan/plan/plan_file.hpp"

namespace artiplan::plan {

enum class Failure {
  none,                ///< the plan is valid
  invalid_task,        ///< the domain/problem cannot be evaluated (free variable, unknown constant, cyclic axioms...)
  unsupported,         ///< a feature outside the validator's fragment (numeric fluents other than total-cost)
  unknown_action,      ///< the step names no action of the domain
  wrong_arity,         ///< the step has the wrong number of arguments
  unknown_object,      ///< an argument is no object or constant
  wrong_type,          ///< an argument is not of its parameter's type
  precondition_false,  ///< the step's precondition does not hold
  undefined_fluent,    ///< the step's cost uses a numeric fluent the problem does not define
  goal_unmet,          ///< every step applied, but the goal does not hold at the end
};
const char* to_string(Failure failure);

struct ValidationOptions {
  /// Keep the state before the plan and after every step in ValidationResult::states.
  bool keep_trace = false;
};

/// A state as sorted ground atom strings, e.g. "(angle-joint d90 j1)".
struct StateSnapshot {
  std::vector<std::string> atoms;    ///< atoms of ordinary (non-derived) predicates
  std::vector<std::string> derived;  ///< atoms of derived predicates, kept apart
};

struct ValidationResult {
  bool valid = false;
  Failure failure = Failure::none;
  /// 1-based index of the first failing step; 0 when no step failed (valid, goal unmet, invalid task).
  std::size_t failed_step = 0;
  std::string failed_action;     ///< the failing step as written, "(pick-up a)"
  pddl::Location failed_location;  ///< where the failing step is in the plan file (when known)
  /// The false part of the precondition or goal, ground: "(angle-joint d90 j1)", "(not (clear a))".
  std::string failed_condition;
  std::string reason;            ///< one sentence: what is wrong
  std::size_t length = 0;        ///< number of steps in the plan
  std::size_t steps_applied = 0; ///< steps applied before the failure (all of them when the plan is valid)
  double cost = 0;               ///< metric value (total-cost) after the applied steps, or steps_applied
  bool has_metric = false;       ///< the cost came from the problem's metric (else unit cost)
  /// With keep_trace: states[0] is the initial state, states[i] the state after step i (i <= steps_applied).
  std::vector<StateSnapshot> states;

  /// "valid: N steps, cost C" or "invalid: step 3 (pick-up a): precondition (clear a) is false".
  [[nodiscard]] std::string summary() const;
};

ValidationResult validate(const pddl::Domain& domain, const pddl::Problem& problem, const Plan& plan,
                          const ValidationOptions& options = {});

/// The same semantics step by step, for callers that drive execution themselves (for instance a test that
/// compares every applicable action's successor with another model).
class PlanExecutor {
 public:
  /// Compiles the lifted task; when it cannot be evaluated, ok() is false and error() says why.
  PlanExecutor(const pddl::Domain& domain, const pddl::Problem& problem);
  ~PlanExecutor();
  PlanExecutor(PlanExecutor&&) noexcept;
  PlanExecutor& operator=(PlanExecutor&&) noexcept;

  [[nodiscard]] bool ok() const;
  [[nodiscard]] Failure error_kind() const;  ///< invalid_task or unsupported when !ok()
  [[nodiscard]] const std::string& error() const;

  struct StepOutcome {
    Failure failure = Failure::none;  ///< none when the step was applied
    std::string failed_condition;
    std::string reason;
    [[nodiscard]] bool applied() const { return failure == Failure::none; }
  };
  /// Checks the step on the current state and, when it is applicable, applies it. A step that fails leaves
  /// the state unchanged.
  StepOutcome apply(const PlanStep& step);

  /// Whether the goal holds now; when it does not, `failed_condition` gets its false part, ground, and
  /// `binding` the quantified variables that make it false ("?b = b2"; empty when none).
  [[nodiscard]] bool goal_holds(std::string* failed_condition = nullptr, std::string* binding = nullptr) const;

  [[nodiscard]] StateSnapshot state() const;
  [[nodiscard]] double cost() const;  ///< total-cost so far (with a metric), or the number of steps applied
  [[nodiscard]] bool has_metric() const;
  void reset();                       ///< back to the initial state, cost 0

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace artiplan::plan
