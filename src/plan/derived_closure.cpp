#include "plan/derived_closure.hpp"

#include "plan/evaluator.hpp"

namespace artiplan::plan::detail {

void recompute_derived(const ValidationModel& task, GroundAtomTable& atoms, AtomSet& state,
                       std::vector<AtomId>& derived_true, std::vector<ObjectId>& binding) {
  for (AtomId id : derived_true) state.erase(id);
  derived_true.clear();
  if (task.rules.empty()) return;
  Evaluator evaluator(atoms, state, binding);
  std::vector<std::uint32_t> head;
  std::size_t begin = 0;
  while (begin < task.rules.size()) {
    const std::uint32_t stratum = task.predicates[task.rules[begin].head].stratum;
    std::size_t end = begin;
    while (end < task.rules.size() && task.predicates[task.rules[end].head].stratum == stratum) ++end;
    // Naive iteration to the fixpoint: lower strata are final, so within a stratum the rules are monotone
    // and adding atoms while enumerating is sound.
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t r = begin; r < end; ++r) {
        const CompiledRule& rule = task.rules[r];
        evaluator.enumerate(rule.body, [&] {
          head.assign(binding.begin(), binding.begin() + static_cast<std::ptrdiff_t>(rule.body.variables.size()));
          const AtomId id = atoms.intern(rule.head, head);
          if (!state.contains(id)) {
            state.insert(id);
            derived_true.push_back(id);
            changed = true;
          }
          return true;
        });
      }
    }
    begin = end;
  }
}

}  // namespace artiplan::plan::detail
