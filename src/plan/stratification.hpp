#pragma once
// Stratifying the :derived rules: a predicate's stratum is at least that of every derived predicate its
// rules use positively, and above that of every one they use negatively, so that evaluating strata in
// order never retracts an atom.

#include <cstdint>
#include <string>
#include <vector>

#include "artiplan/pddl/ast.hpp"

namespace artiplan::plan::detail {

/// The stratum of each rule's head, in the order of domain.derived_predicates; false (with `why`) when
/// the rules are not stratifiable (a derived predicate depends negatively on itself).
bool stratify(const pddl::Domain& domain, std::vector<std::uint32_t>& rule_strata, std::string& why);

}  // namespace artiplan::plan::detail
