#pragma once
// A unary predicate written as the type of a quantified variable, `(exists (?p - conflict_a) ...)`: PDDL 1.2
// let unary predicates act as types, and IPC 2000's original miconic ADL domain relies on it. Read as
// `(exists (?p) (and (conflict_a ?p) ...))`, `(forall (?p) (imply (conflict_a ?p) ...))` and, in effects,
// `(forall (?p) (when (conflict_a ?p) ...))`, with a warning at the variable.

#include "artiplan/pddl/ast.hpp"
#include "artiplan/pddl/diagnostics.hpp"

namespace artiplan::pddl::detail {

/// Rewrites every quantifier of the domain's actions and derived predicates whose variable's type is no
/// declared type but a unary predicate (the rest is left for the checks to report).
void rewrite_predicate_types(Domain& domain, Diagnostics& diagnostics);

}  // namespace artiplan::pddl::detail
