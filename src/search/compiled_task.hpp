#pragma once
// The Task translated once into what the search loop needs: finite-domain conditions and assignments over
// packed states, operators' effects in flat arrays, and "value shift" groups. A shift group is the set of
// conditional effects of one operator that say "if X = a then X := map(a)" for many values a of one
// variable X (the conditional articulated model is made of them); it is applied as one table lookup instead
// of one condition test per value.

#include <cstdint>
#include <span>
#include <vector>

#include "artiplan/task/task.hpp"
#include "search/state_layout.hpp"

namespace artiplan::search::detail {

/// X = value (equal) or X != value (not equal).
struct Condition {
  std::uint32_t var = 0;
  std::uint32_t value = 0;
  bool equal = true;
};

/// A variable-value pair: an FDR atom.
struct Assignment {
  std::uint32_t var = 0;
  std::uint32_t value = 0;
};

struct Range {
  std::uint32_t begin = 0;
  std::uint32_t end = 0;
  [[nodiscard]] bool empty() const { return begin == end; }
  [[nodiscard]] std::uint32_t size() const { return end - begin; }
};

struct CompiledEffect {
  Range condition;  // into conditions
  Range del;        // into atoms: facts made false (when they held)
  Range add;        // into atoms: facts made true
};

struct Shift {
  std::uint32_t var = 0;
  std::uint32_t table = 0;  // into shift_table: new value = shift_table[table + old value]
};

struct CompiledOperator {
  Range precondition;  // every condition, for brute-force checks (equalities and inequalities)
  Range inequality;    // the "X != a" conditions only, which the successor generator checks after its tree
  Range del;           // unconditional deletes
  Range add;           // unconditional adds
  Range shifts;        // into shifts
  Range effects;       // into effects (the conditional effects not covered by shifts)
  std::int64_t cost = 1;
  bool satisfiable = true;  // false when the precondition contradicts itself
};

struct CompiledAxiom {
  Range body;  // into conditions
  Assignment head;
};

class CompiledTask {
 public:
  explicit CompiledTask(const task::Task& task);
  /// Packs task.initial_facts() into initial_state again (after Task::replace_initial).
  void refresh_initial_state();

  const task::Task& task;
  StateLayout layout;
  std::vector<std::uint32_t> domain_size;
  std::vector<std::uint32_t> none_value;   // domain_size when the variable has no "none" value
  std::vector<std::uint32_t> atom_offset;  // atom index of (var, value) = atom_offset[var] + value
  std::uint32_t num_atoms = 0;
  /// The fact of each atom (var, value), or no_fact for a "none" value: decoding a packed state reads this
  /// flat table instead of the task's variables.
  static constexpr task::FactId no_fact = ~task::FactId{0};
  std::vector<task::FactId> atom_fact;

  std::vector<Condition> conditions;
  std::vector<Assignment> atoms;
  std::vector<CompiledEffect> effects;
  std::vector<Shift> shifts;
  std::vector<std::uint32_t> shift_table;
  std::vector<CompiledOperator> operators;

  std::vector<CompiledAxiom> axioms;           // sorted by layer
  std::vector<Range> axiom_layers;             // into axioms
  std::vector<std::uint32_t> derived_vars;     // reset to their default (false) before evaluation
  std::vector<std::uint32_t> derived_default;  // per entry of derived_vars
  std::vector<Condition> goal;
  std::vector<Word> initial_state;

  std::size_t num_shift_groups = 0;  // statistics of the compilation
  std::size_t num_shifted_effects = 0;

  [[nodiscard]] std::span<const Condition> span(Range r) const { return {conditions.data() + r.begin, r.size()}; }
  [[nodiscard]] std::span<const Assignment> atom_span(Range r) const { return {atoms.data() + r.begin, r.size()}; }

  [[nodiscard]] bool satisfied(const Word* state, const Condition& c) const {
    return (layout.get(state, c.var) == c.value) == c.equal;
  }
  [[nodiscard]] bool satisfied(const Word* state, Range r) const {
    for (std::uint32_t i = r.begin; i < r.end; ++i)
      if (!satisfied(state, conditions[i])) return false;
    return true;
  }
  [[nodiscard]] bool is_goal(const Word* state) const {
    for (const Condition& c : goal)
      if (!satisfied(state, c)) return false;
    return true;
  }
  [[nodiscard]] std::uint32_t unsatisfied_goals(const Word* state) const {
    std::uint32_t n = 0;
    for (const Condition& c : goal) n += satisfied(state, c) ? 0U : 1U;
    return n;
  }
  /// The literal as a condition over variables (negations of two-valued variables become equalities).
  [[nodiscard]] Condition to_condition(const task::Literal& literal) const;
};

}  // namespace artiplan::search::detail
