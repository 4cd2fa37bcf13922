#pragma once
// Computing successor states on packed states: PDDL semantics for conditional effects (every condition is read
// in the state before; deletes first, then adds) and derived variables recomputed after each step by a
// stratified, counter-based fixpoint per axiom layer.

#include <cstdint>
#include <vector>

#include "search/compiled_task.hpp"

namespace artiplan::search::detail {

class Transition {
 public:
  explicit Transition(const CompiledTask& task);

  /// Writes the successor of `state` under operator `op` into `out` (task.layout.words() words; must not
  /// alias `state`), axioms included.
  void apply(const Word* state, std::uint32_t op, Word* out);
  /// Resets the derived variables and evaluates the axioms on `state` in place.
  void evaluate_axioms(Word* state);
  /// The initial state, axioms evaluated.
  void initial_state(Word* out);

 private:
  const CompiledTask& task_;
  std::vector<std::uint32_t> fired_;  // conditional effects that fire, per apply()
  // Axiom evaluation: per axiom, the number of false body conditions; per atom, the axioms (of any layer)
  // whose body has it as an equality.
  std::vector<std::uint32_t> counter_;
  std::vector<std::uint32_t> watch_begin_;  // per atom, into watch_
  std::vector<std::uint32_t> watch_;
  std::vector<std::uint32_t> queue_;
};

}  // namespace artiplan::search::detail
