#pragma once
// Variables that no operator able to apply from a state can read: their values cannot change what happens
// next, so states that differ only in them are one state for duplicate detection.
//
// An operator can apply from state s when its precondition holds in the delete relaxation from s. A variable is
// idle in s when no such operator reads it (in its precondition or an effect condition) and the goal does not
// name it. Setting an idle variable to its "none" value changes nothing that can happen: only variables that
// are always read as "= a" for a real value a are ever set so (then "none" satisfies no condition on them), so
// the operators applicable in the changed state are those applicable in s, with the same effects elsewhere.
// In cave diving, the tanks a diver still holds after decompressing are idle: no step can use them again.
//
// A variable without a "none" value is frozen in s when every operator that reads it (a precondition or an
// effect condition) needs some other atom unreachable from s, and the goal does not name it: no step can read
// it again, whatever its value (a decompressed diver's free capacity). Frozen variables are set to their
// first value; that makes no operator applicable, since each reader still misses the other atom.
//
// With junk pruning, the operators that junk_objects.hpp prunes in s do not count as able to apply: then what
// only they read is cleared too (an empty tank on the floor). That loses completeness (junk_objects.hpp).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "search/compiled_task.hpp"
#include "search/junk_objects.hpp"

namespace artiplan::search::detail {

class IdleVariables {
 public:
  explicit IdleVariables(const CompiledTask& task);

  /// Whether no variable can ever be idle or frozen (nothing to do).
  [[nodiscard]] bool empty() const { return candidates_.empty() && frozen_.empty(); }

  /// How much clear_idle() removes: the idle variables, or also what junk objects' pruned operators read.
  enum class Clearing : std::uint8_t { off, idle, idle_and_junk };

  /// Names the objects that object symmetry interchanges, with the operators naming each (by an argument or a
  /// fact), increasing: they are the candidates for junk (junk_objects.hpp), and variables naming them are never
  /// frozen (their values decide which of them a symmetry can sort).
  void set_interchangeable(const std::vector<std::string>& objects,
                           const std::vector<std::vector<std::uint32_t>>& operators_naming);
  /// Whether junk pruning can remove anything.
  [[nodiscard]] bool watches_junk() const { return junk_.has_value() && !junk_->empty(); }
  /// Whether some object can be junk with a binding move (a spare that a step can pick up and put down).
  [[nodiscard]] bool has_carried_spares() const { return watches_junk() && junk_->has_binding_moves(); }

  struct Workspace {
    std::vector<std::uint32_t> missing;  // per unit: conditions not yet reached
    std::vector<std::uint8_t> reached;   // per atom
    std::vector<std::uint32_t> queue;
    std::vector<std::uint8_t> read;    // per candidate variable: read by an operator that can apply from `basis`
    std::vector<std::uint8_t> frozen;  // per variable of frozen_: frozen in `basis`
    bool dead_end = false;             // the goal is unreachable from `basis` in the delete relaxation
    std::vector<Word> basis;           // the state `read` was computed for
    Clearing basis_clearing = Clearing::off;
    std::vector<std::uint32_t> live_ops, pruned;  // operators that can apply from `basis`; junk ones pruned
    std::vector<std::uint8_t> live, is_pruned;    // per operator
  };
  /// Sets the variables idle in `state` to "none". With `parent` (a state `state` was reached from in one step),
  /// the variables idle in the parent are cleared instead: they are idle in `state` too (what can apply from a
  /// successor can apply from its parent), and the parent's are computed once for all its successors.
  /// Returns true when the goal is unreachable from the parent (or `state`) in the delete relaxation, as found
  /// on the way (false when nothing was left to clear and so nothing computed): no successor can reach it.
  bool clear_idle(Word* state, Workspace& workspace, const Word* parent = nullptr,
                  Clearing clearing = Clearing::idle) const;

 private:
  // An operator, or one of its conditional effects (its precondition and the effect's condition), as a
  // relaxed step: it fires once every atom it needs is reached.
  struct Unit {
    std::uint32_t outputs_begin = 0, outputs_end = 0;  // into outputs_: atoms reached when it fires
    std::uint32_t op = 0;
    bool whole_operator = false;  // the operator itself (then it can apply when it fires)
  };
  // Fills workspace.read for `state`: a fixpoint of relaxed reachability.
  void compute_reads(const Word* state, Workspace& workspace, Clearing clearing) const;

  const CompiledTask& task_;
  std::vector<std::uint32_t> candidates_;       // variables that may be idle
  std::vector<std::uint32_t> candidate_index_;  // per variable: its index in candidates_, or none
  std::vector<Unit> units_;
  std::vector<std::uint32_t>
      initial_missing_;  // per unit: the distinct atoms it needs, counted (copied at the start of a fixpoint)
  std::vector<std::uint32_t> unconditional_units_;  // units that need nothing
  std::vector<std::uint32_t> outputs_;
  std::vector<std::uint32_t> users_begin_, users_;                          // per atom: the units that need it
  std::vector<std::uint32_t> candidate_readers_begin_, candidate_readers_;  // per candidate: the operators reading it
  std::optional<JunkObjects> junk_;
  std::vector<std::uint32_t> unit_atoms_begin_, unit_atoms_;  // per unit: the atoms it needs
  std::vector<std::uint32_t> atom_var_;
  // Variables without "none" that may be frozen, and for each the units that read it.
  std::vector<std::uint32_t> frozen_;
  std::vector<std::uint32_t> readers_begin_, readers_;
};

}  // namespace artiplan::search::detail
