#pragma once
// Objects that can only be carried about: an empty air tank in cave diving, a parcel no goal names.
//
// An object is junk in state s when no goal condition names it and every operator that names it and can still
// apply from s (in the delete relaxation) has an inverse: an operator undoing exactly its changes (putting
// down what the other picked up). Such an object can serve a plan only through the side effects of those
// moves on other objects' variables (a diver's free capacity). Its binding moves, those that attach it to the
// object their side effects are on (picking it up), are pruned; what frees that object (putting it down) is
// kept. A junk object without side effects is pruned altogether.
//
// Pruning only removes operators from a state, so every plan found with it is a plan of the task; but a
// search that prunes is no longer complete or optimal (a task could need to pick up an empty tank).

#include <cstdint>
#include <string>
#include <vector>

#include "search/compiled_task.hpp"

namespace artiplan::search::detail {

class JunkObjects {
 public:
  /// Watches the named objects of `task`; operators_naming[i] are the operators naming objects[i] (by an
  /// argument, or a fact they read or write), increasing.
  JunkObjects(const CompiledTask& task, const std::vector<std::string>& objects,
              const std::vector<std::vector<std::uint32_t>>& operators_naming);

  [[nodiscard]] bool empty() const { return objects_.empty(); }
  /// Whether some watched object has a binding move (one that pruning can remove while keeping its inverse).
  [[nodiscard]] bool has_binding_moves() const { return has_binding_moves_; }

  /// Appends to `pruned` the operators of the objects junk in a state from which exactly the operators with
  /// live[op] != 0 can apply, and sets is_pruned[op] for each (both cleared by the caller).
  void prune(const std::vector<std::uint8_t>& live, std::vector<std::uint32_t>& pruned,
             std::vector<std::uint8_t>& is_pruned) const;

 private:
  // The operators naming an object, by what they do to it.
  struct Watched {
    std::vector<std::uint32_t> lasting;  // without an inverse: one that can apply makes the object no junk
    std::vector<std::uint32_t> sided;    // with an inverse and side effects (on variables not naming it)
    std::vector<std::uint32_t> binding;  // sided ones that attach it to an object of their side effects
    std::vector<std::uint32_t> all;
  };
  std::vector<Watched> objects_;
  bool has_binding_moves_ = false;
};

}  // namespace artiplan::search::detail
