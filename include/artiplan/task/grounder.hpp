#pragma once
// From the lifted AST to a grounded Task: normalise, ground by relaxed reachability, find mutex groups.

#include <cstddef>
#include <functional>
#include <stdexcept>

#include "artiplan/pddl/ast.hpp"
#include "artiplan/task/task.hpp"

namespace artiplan::task {

struct GroundingOptions {
  bool find_mutex_groups = true;  ///< off: every fact is a binary variable
  /// Keep one of several operators whose preconditions, effects and cost are identical (they differ only
  /// in their arguments, e.g. the two link orders of one rotation); either is a valid plan step.
  bool merge_duplicate_operators = true;
  /// Ground "shift" effects (a forall/when that moves one atom of a family to another through static facts,
  /// as in "turn every affected joint by one step") into value maps (see ValueMapEffect), once per binding of
  /// the action variables they read, instead of one conditional effect per instance. Off: one effect each.
  bool value_maps = true;
  /// A precondition whose disjunctive normal form has more conjunctions than this is compiled into
  /// derived predicates instead of being split into operator copies.
  std::size_t max_disjunction_copies = 16;
  /// Asked between the grounding phases and every few operators instantiated (so it should be cheap, e.g. a
  /// clock read against a deadline): once it returns true, ground() throws TimeLimitError. Empty: never.
  std::function<bool()> stop;
};

/// Thrown by ground() when GroundingOptions::stop asked it to give up (a time limit that grounding used up).
class TimeLimitError : public std::runtime_error {
 public:
  TimeLimitError() : std::runtime_error("time limit reached during grounding") {}
};

struct GroundingStatistics {
  double normalize_seconds = 0;
  double ground_seconds = 0;
  double mutex_seconds = 0;
  double total_seconds = 0;
  std::size_t relaxed_reachable_facts = 0;  ///< before static facts are removed
  std::size_t static_facts = 0;             ///< true static facts, evaluated away
  std::size_t pruned_operators = 0;         ///< operators dropped as never applicable
  std::size_t mutex_groups = 0;             ///< variables with more than one fact
  std::size_t duplicate_operators = 0;      ///< operators merged into an identical one (see GroundingOptions)
  std::size_t compiled_disjunctions = 0;    ///< disjunctions compiled into derived predicates
  std::size_t invariant_candidates = 0;     ///< invariant candidates checked by the mutex analysis
};

/// Thrown for well-formed input that uses a construct the grounder does not support (for example a
/// conditional action cost or a metric other than total-cost). It is a PddlError, with located diagnostics.
class UnsupportedError : public pddl::PddlError {
 public:
  using pddl::PddlError::PddlError;
};

/// Grounds a (checked) domain and problem. Throws pddl::PddlError for input the grounder refuses (with the
/// location of the construct), std::length_error when the task exceeds 32-bit ids.
Task ground(const pddl::Domain& domain, const pddl::Problem& problem, const GroundingOptions& options = {},
            GroundingStatistics* statistics = nullptr);

}  // namespace artiplan::task
