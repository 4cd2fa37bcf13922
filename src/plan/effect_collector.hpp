#pragma once
// Collecting what an action does: every add, delete and cost increase, with all effect conditions
// evaluated on the state before the action (the caller applies the lists afterwards).

#include <string>
#include <vector>

#include "plan/evaluator.hpp"
#include "plan/validation_model.hpp"

namespace artiplan::plan::detail {

struct CollectedEffects {
  std::vector<AtomId> adds;
  std::vector<AtomId> deletes;
  double cost = 0;
  bool cost_undefined = false;
  CompiledAtom undefined_fluent;            ///< the first undefined fluent
  std::vector<ObjectId> undefined_arguments;  ///< its arguments
  void clear() {
    adds.clear();
    deletes.clear();
    cost = 0;
    cost_undefined = false;
  }
};

/// Adds to `out` what `effect` does under the evaluator's binding; new atoms are interned in `atoms`.
void collect_effects(const ValidationModel& task, const EffNode& effect, Evaluator& evaluator, GroundAtomTable& atoms,
                     CollectedEffects& out);

}  // namespace artiplan::plan::detail
