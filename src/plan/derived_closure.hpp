#pragma once
// Derived predicates: the stratified fixpoint of the :derived rules, recomputed on every state.

#include <vector>

#include "plan/ground_atom_table.hpp"
#include "plan/validation_model.hpp"

namespace artiplan::plan::detail {

/// Removes the derived atoms listed in `derived_true` from `state`, then adds the fixpoint of the rules
/// (stratum by stratum), listing the new derived atoms in `derived_true`.
void recompute_derived(const ValidationModel& task, GroundAtomTable& atoms, AtomSet& state,
                       std::vector<AtomId>& derived_true, std::vector<ObjectId>& binding);

}  // namespace artiplan::plan::detail
