#pragma once
// Semantic checks on a parsed AST: names, arities, types, duplicates, requirements. Sloppy but unambiguous
// input is repaired in place (with a warning), e.g. a type used but never declared is declared under object.

#include "artiplan/pddl/ast.hpp"
#include "artiplan/pddl/diagnostics.hpp"

namespace artiplan::pddl::detail {

void check_domain(Domain& domain, Diagnostics& diagnostics);
void check_problem(Problem& problem, const Domain& domain, Diagnostics& diagnostics);

}  // namespace artiplan::pddl::detail
