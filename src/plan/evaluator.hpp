#pragma once
// Evaluating compiled conditions on a state (a set of ground atoms) under a binding of the variable slots.

#include <vector>

#include "plan/ground_atom_table.hpp"
#include "plan/validation_model.hpp"

namespace artiplan::plan::detail {

class Evaluator {
 public:
  Evaluator(const GroundAtomTable& atoms, const AtomSet& state, std::vector<ObjectId>& binding)
      : atoms_(atoms), state_(state), binding_(binding) {}

  [[nodiscard]] bool holds(const CondNode& node);

  /// The id of the atom under the current binding, or no_atom when no such atom was ever interned.
  [[nodiscard]] AtomId find(const CompiledAtom& atom);
  /// The atom's arguments under the current binding (the buffer is reused: copy before the next call).
  [[nodiscard]] const std::vector<std::uint32_t>& arguments(const CompiledAtom& atom);

  /// Calls `leaf()` for every binding of q's variables that passes its filters, checking each filter as
  /// soon as its variables are bound. `leaf` returns false to stop; enumerate then returns false too.
  template <typename Leaf>
  bool enumerate(const Quantifier& q, Leaf&& leaf, std::size_t depth = 0) {
    for (std::uint32_t i = q.level_begin[depth]; i < q.level_begin[depth + 1]; ++i)
      if (!holds(q.filters[i])) return true;
    if (depth == q.variables.size()) return leaf();
    const QuantifiedVariable& v = q.variables[depth];
    for (ObjectId o : v.domain) {
      binding_[v.slot] = o;
      if (!enumerate(q, leaf, depth + 1)) return false;
    }
    return true;
  }

  [[nodiscard]] std::vector<ObjectId>& binding() { return binding_; }

 private:
  const GroundAtomTable& atoms_;
  const AtomSet& state_;
  std::vector<ObjectId>& binding_;
  std::vector<std::uint32_t> key_;
};

}  // namespace artiplan::plan::detail
