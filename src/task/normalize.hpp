#pragma once
// Normalisation: from the checked AST to the integer-coded LiftedTask (see lifted.hpp).

#include <cstddef>

#include "artiplan/pddl/ast.hpp"
#include "task/lifted.hpp"

namespace artiplan::task::detail {

struct NormalizeOptions {
  /// A precondition whose disjunctive normal form has more conjunctions than this is not split into
  /// operator copies; its disjunctions are compiled into derived predicates instead.
  std::size_t max_disjunction_copies = 16;
};

/// Throws pddl::PddlError (located) for input it cannot make sense of, UnsupportedError for constructs
/// outside the supported fragment (conditional costs, other metrics, ...).
LiftedTask normalize(const pddl::Domain& domain, const pddl::Problem& problem, const NormalizeOptions& options = {});

}  // namespace artiplan::task::detail
