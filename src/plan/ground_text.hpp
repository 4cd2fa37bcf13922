#pragma once
// Printing compiled atoms and conditions as PDDL text with the bound variables replaced by their objects,
// and explaining why a condition is false (its innermost false part, ground).

#include <string>
#include <vector>

#include "plan/evaluator.hpp"
#include "plan/validation_model.hpp"

namespace artiplan::plan::detail {

std::string atom_text(const ValidationModel& task, const GroundAtomTable& atoms, AtomId id);

class GroundPrinter {
 public:
  /// Slots below `bound_slots` print as their objects, the others as their variable names.
  GroundPrinter(const ValidationModel& task, const SlotNames& names, std::vector<ObjectId>& binding,
                std::size_t bound_slots);

  [[nodiscard]] std::string text(const CompiledAtom& atom) const;
  [[nodiscard]] std::string text(const CondNode& node) const;

  struct Explanation {
    std::string condition;  ///< the false part, ground: "(clear b2)"
    std::string binding;    ///< the quantified variables that make it false: "?x = b2"; may be empty
  };
  /// Why `node`, which must be false under the current binding and state, is false.
  Explanation explain(const CondNode& node, Evaluator& evaluator);

 private:
  [[nodiscard]] std::string term(const Term& t) const;
  [[nodiscard]] std::string variables(const Quantifier& q) const;
  [[nodiscard]] std::string filters(const Quantifier& q) const;

  const ValidationModel& task_;
  const SlotNames& names_;
  std::vector<ObjectId>& binding_;
  std::vector<bool> bound_;
};

}  // namespace artiplan::plan::detail
