#pragma once
// Interchangeable objects: state-dependent symmetry reduction by swapping two objects.
//
// Swapping objects a and b renames every fact and operator that mentions them. The swap is a symmetry of the
// task from a state s on when it maps the goal to itself and every operator that may still apply after s to an
// operator with the same (renamed) precondition, effects and cost. The operators for which that fails (the
// "breakers" of the pair: in cave diving the tank-preparation steps, whose static successor relation orders the
// tanks) are allowed when they can never apply again from s: some precondition value is unreachable in its
// variable's domain transition graph from the value in s. Then s and its swapped image have isomorphic futures,
// and a search may keep one of them. canonicalise() swaps pairs while that makes the packed state smaller, so
// states that differ only in which of such objects plays which role are usually stored once.

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "search/compiled_task.hpp"
#include "search/transition.hpp"

namespace artiplan::search::detail {

class ObjectSymmetry {
 public:
  /// Finds the candidate pairs of `task`. Tasks with axioms get none; so do tasks too large for the analysis.
  explicit ObjectSymmetry(const CompiledTask& task);

  [[nodiscard]] bool empty() const { return pairs_.empty(); }
  [[nodiscard]] std::size_t num_pairs() const { return pairs_.size(); }

  /// The caller's buffers, so that searches on several threads can share this object.
  struct Workspace {
    std::vector<Word> image;
    std::vector<std::uint32_t> stamp;  // per operator: the call in which `dead` was computed
    std::vector<std::uint8_t> dead;
    std::uint32_t call = 0;
  };
  /// Replaces `state` by a smaller equivalent state, appending the pairs swapped (in order) to `swaps` when
  /// given.
  void canonicalise(Word* state, Workspace& workspace, std::vector<std::uint32_t>* swaps = nullptr) const;

  /// The plan in the original state space for a path found over canonical states: `ops[k]` was applied to
  /// `states[k]` (states[0] the initial state, not canonicalised; states[k+1] = canonicalise(successor); the
  /// last state may be left out).
  /// Throws std::logic_error if the mapped plan does not reach the goal (a bug).
  [[nodiscard]] std::vector<std::uint32_t> original_plan(const std::vector<const Word*>& states,
                                                         const std::vector<std::uint32_t>& ops) const;

 private:
  struct Move {
    std::uint32_t from_var = 0, to_var = 0;
    std::uint32_t table = 0;  // into value_tables_: value of to_var by value of from_var
  };
  struct Pair {
    std::uint32_t a = 0, b = 0;  // object ids
    std::vector<Move> moves;
    std::vector<std::uint32_t> words;     // the words the moves write, increasing
    std::vector<std::uint32_t> breakers;  // operators without a matching image
  };
  [[nodiscard]] bool dead(const Word* state, std::uint32_t op) const;
  [[nodiscard]] bool breakers_dead(const Word* state, const Pair& pair) const;
  [[nodiscard]] std::uint32_t object_id(const std::string& name) const;
  [[nodiscard]] std::string operator_key(std::uint32_t op, const std::vector<std::uint32_t>& renaming) const;

  const CompiledTask& task_;
  std::vector<Pair> pairs_;
  std::vector<std::uint32_t> value_tables_;
  // Per variable, the values reachable from each value in its domain transition graph (variables of at most
  // 64 values; larger ones count as fully reachable).
  std::vector<std::vector<std::uint64_t>> reachable_;
  std::vector<std::string> objects_;
  std::unordered_map<std::string, std::uint32_t> object_ids_;
  std::unordered_map<std::string, std::uint32_t> operator_index_;  // "name obj obj ..." -> operator
};

}  // namespace artiplan::search::detail
