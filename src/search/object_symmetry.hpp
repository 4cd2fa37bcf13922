#pragma once
// Interchangeable objects: state-dependent symmetry reduction by swapping two objects.
//
// Swapping objects a and b renames every fact and operator that mentions them. The swap is a symmetry of the
// task from a state s on when it maps the goal to itself and every operator that may still apply after s to an
// operator with the same (renamed) precondition, effects and cost. The operators for which that fails (the
// "breakers" of the pair: in cave diving the tank-preparation steps, whose static successor relation orders the
// tanks) are allowed when they can never apply again from s: some precondition value is unreachable in its
// variable's domain transition graph from the value in s. Then s and its swapped image have isomorphic futures,
// and a search may keep one of them. Objects any two of which swap in every state, each swap exchanging their own
// variables value for value, form a clique (childsnack's sandwiches): canonicalise() sorts a clique's rows of
// values, and swaps the other pairs while that makes the packed state smaller. Objects any two of which swap in
// this way once their own breakers are dead (cave diving's tanks, once taken out of storage) form a guarded
// clique: in each state its members whose breakers are dead, and whose swaps leave the shared variables' values
// alone (the storage's next tank), are sorted the same way. States that differ only in which of such objects
// plays which role are so usually stored once; and
// drop_symmetric_operators() keeps a search from generating the successors that a swap fixing the expanded
// state maps onto each other (making a sandwich from one of 13 identical bread portions is one operator, not 13).

#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "search/compiled_task.hpp"
#include "search/idle_variables.hpp"
#include "search/transition.hpp"

namespace artiplan::search::detail {

class ObjectSymmetry {
 public:
  /// Finds the candidate pairs of `task`. Tasks with axioms get none; so do tasks too large for the analysis.
  explicit ObjectSymmetry(const CompiledTask& task);

  [[nodiscard]] bool empty() const { return pairs_.empty() && cliques_.empty(); }
  /// Whether junk pruning (idle_variables.hpp) has objects to watch.
  [[nodiscard]] bool watches_junk() const { return idle_.watches_junk(); }
  /// Whether some interchangeable object can be junk with a binding move (an air tank a diver can pick up).
  [[nodiscard]] bool has_carried_spares() const { return idle_.has_carried_spares(); }
  /// Pairs whose swap is checked on its own (a symmetry once some operators can no longer apply).
  [[nodiscard]] std::size_t num_pairs() const { return pairs_.size(); }
  /// Sets of objects every two of which can be swapped in every state; states hold them sorted.
  [[nodiscard]] std::size_t num_cliques() const;
  /// Sets of objects every two of which can be swapped in the states where both are free of their breakers;
  /// states hold those members sorted.
  [[nodiscard]] std::size_t num_guarded_cliques() const;

  /// The caller's buffers, so that searches on several threads can share this object.
  struct Workspace {
    std::vector<Word> image;
    std::vector<std::uint32_t> stamp;  // per operator: the call in which `dead` was computed
    std::vector<std::uint8_t> dead;
    std::vector<std::uint32_t> alive_hint;  // per pair: the breaker last found alive (states in a row are alike)
    std::vector<std::uint32_t> pair_stamp;  // per pair: the round it was queued for the next in
    std::vector<std::uint32_t> queue, next_queue;
    std::vector<std::vector<std::uint32_t>> smaller_twins;  // per object: the smaller objects a fixing swap maps to it
    std::vector<std::uint32_t> objects_with_twins;
    std::vector<std::uint32_t> keys, order, at_position, position_of;  // sorting one clique's rows
    std::vector<std::uint32_t> members;                                // the clique's members taking part
    std::vector<std::uint32_t> member_hint;  // per guarded-clique member (all cliques' in a row): as alive_hint
    std::vector<std::uint8_t> clique_dirty;
    std::uint32_t call = 0;
    IdleVariables::Workspace idle;
    // What canonicalise() clears first. Off by default: heuristics and novelty would then see "none" values that
    // the state did not have (in childsnack, BFWS with idle variables cleared expands 15 times as many states).
    IdleVariables::Clearing clearing = IdleVariables::Clearing::off;
    // Set by canonicalise() when clearing found the goal unreachable in the delete relaxation from the parent
    // (or the state): the state is a dead end.
    bool dead_end = false;
  };
  /// A swap of two objects' roles, as canonicalise() applied it.
  using Swap = std::pair<std::uint32_t, std::uint32_t>;
  /// Replaces `state` by a smaller equivalent state (with workspace.clearing, its idle variables cleared
  /// first, and with junk pruning what only junk objects' pruned operators read: idle_variables.hpp), appending
  /// the pairs swapped (in order) to `swaps` when given. `parent`, when given, is the canonical form of the state that
  /// `state` was reached from: then the pairs whose variables do not differ from it are not tried first (they were
  /// tried on it).
  void canonicalise(Word* state, Workspace& workspace, std::vector<Swap>* swaps = nullptr,
                    const Word* parent = nullptr) const;

  /// Removes from `ops` (operators applicable in `state`) those that a swap fixing `state` maps onto an
  /// operator with a smaller object in place of a larger one: their successors are swaps of the one kept.
  void drop_symmetric_operators(const Word* state, std::vector<std::uint32_t>& ops, Workspace& workspace) const;

  /// The plan in the original state space for a path found over canonical states: `ops[k]` was applied to
  /// `states[k]` (states[0] the initial state, not canonicalised; states[k+1] = canonicalise(successor), with
  /// states[k] as the parent for k > 0; the last state may be left out; `clearing` as the search's workspace).
  /// Throws std::logic_error if the mapped plan does not reach the goal (a bug).
  [[nodiscard]] std::vector<std::uint32_t> original_plan(
      const std::vector<const Word*>& states, const std::vector<std::uint32_t>& ops,
      IdleVariables::Clearing clearing = IdleVariables::Clearing::off) const;

 private:
  struct Move {
    std::uint32_t from_var = 0, to_var = 0;
    std::uint32_t table = 0;  // into value_tables_: value of to_var by value of from_var
  };
  // A precondition shared by breakers[begin, end): when its value is unreachable they are all dead, and only
  // otherwise are they checked one by one.
  struct Guard {
    std::uint32_t var = 0, value = 0;
    std::uint32_t begin = 0, end = 0;
  };
  // When a guarded clique's member takes part: every breaker dead (judged by preconditions on variables outside
  // the clique's rows, which its swaps leave alone), and no shared variable at a value its swaps move.
  struct MemberCondition {
    std::vector<std::uint32_t> breakers;  // the breakers of its pairs in the clique that name it, by guard
    std::vector<Guard> guards;
    std::vector<std::pair<std::uint32_t, std::uint64_t>> moved_values;  // shared variable, values (bit set)
  };
  struct Pair {
    std::uint32_t a = 0, b = 0;  // object ids
    std::vector<Move> moves;
    std::vector<std::uint32_t> words;     // the words the moves write, increasing
    std::vector<std::uint32_t> word_end;  // moves[word_end[i-1], word_end[i]) write words[i] (moves by word)
    std::vector<std::uint32_t> breakers;  // operators without a matching image, grouped by guard
    std::vector<Guard> guards;            // cover every breaker
  };
  // Objects any two of which a swap exchanges the own variables of, value for value, in every state (no
  // breakers): a state is canonical when their rows of values are in increasing order. Row i, the variables of
  // objects[i], is vars[i * width, (i + 1) * width), aligned so that the swap of objects i and j exchanges
  // vars[i * width + k] and vars[j * width + k].
  struct Clique {
    std::vector<std::uint32_t> objects;  // increasing ids
    std::uint32_t width = 0;
    std::vector<std::uint32_t> vars;
    std::vector<MemberCondition> conditions;  // per member, for a guarded clique; empty for a plain one
    std::uint32_t first_hint = 0;             // its members' entries in Workspace::member_hint
  };
  // How the pair's swap of `state` compares with it: < 0 smaller, 0 the same, > 0 larger (the words compared are
  // written to `image`).
  [[nodiscard]] int compare_image(const Word* state, const Pair& pair, std::vector<Word>& image) const;
  [[nodiscard]] bool unreachable(const Word* state, std::uint32_t var, std::uint32_t value) const;
  [[nodiscard]] bool dead(const Word* state, std::uint32_t op) const;
  // dead() memoised in the workspace until the next new_dead_cache() (a new state, or the state changed).
  void new_dead_cache(Workspace& workspace) const;
  [[nodiscard]] bool dead_cached(const Word* state, std::uint32_t op, Workspace& workspace) const;
  // Whether every breaker of `pair` is dead in `state`; `op_dead` answers for one operator. `hint` is a
  // breaker index to try first, set to the one found alive.
  template <class Breakers, class OpDead>
  [[nodiscard]] bool breakers_dead(const Word* state, const Breakers& set, OpDead&& op_dead, std::uint32_t& hint) const;
  // Orders `breakers` by guards (preconditions on the variables `usable` accepts) that cover them all.
  void group_breakers(std::vector<std::uint32_t>& breakers, std::vector<Guard>& guards,
                      const std::function<bool(std::uint32_t)>& usable) const;
  // Whether some precondition of `op` on a variable outside clique c's rows is unreachable in `state`.
  [[nodiscard]] bool dead_outside_rows(const Word* state, std::uint32_t op, std::uint32_t c) const;
  // Fills workspace.members with the members of clique c that take part in `state` (all of a plain clique's).
  void taking_part(const Word* state, std::uint32_t c, Workspace& workspace) const;
  // Turns groups of objects every two of which form a pair with breakers, exchanging their own variables value
  // for value apart from shared variables, into guarded cliques, and drops those pairs. `touches(op, object)`
  // tells whether an operator names the object.
  void find_guarded_cliques(const std::vector<std::vector<std::uint32_t>>& object_vars,
                            const std::function<bool(std::uint32_t, std::uint32_t)>& touches);
  // As plain_exchange, but a move of a variable onto itself (values renamed, the storage's next tank) is allowed
  // and its values moved returned in `shared` (false when such a variable has more than 64 values).
  [[nodiscard]] bool guarded_exchange(const Pair& pair, const std::vector<std::vector<std::uint32_t>>& object_vars,
                                      std::vector<std::uint32_t>& a_vars, std::vector<std::uint32_t>& b_vars,
                                      std::vector<std::pair<std::uint32_t, std::uint64_t>>& shared) const;
  // Splits each group of candidate objects into cliques (a star of clean swaps from one member: a composition of
  // task symmetries is one) and keeps the pairs across cliques whose swap `analyse` accepts.
  void find_pairs_and_cliques(const std::map<std::set<std::string>, std::vector<std::uint32_t>>& groups,
                              const std::vector<std::vector<std::uint32_t>>& object_vars,
                              const std::function<bool(std::uint32_t, std::uint32_t, Pair&)>& analyse);
  // Whether the swap of a and b only exchanges variables of a with variables of b, value for value; then
  // a_vars (increasing) and b_vars are the variables it exchanges, aligned.
  [[nodiscard]] bool plain_exchange(const Pair& pair, const std::vector<std::vector<std::uint32_t>>& object_vars,
                                    std::vector<std::uint32_t>& a_vars, std::vector<std::uint32_t>& b_vars) const;
  // Puts the rows of clique c in increasing order by swaps (appended to `swaps`); `moved` is called with each
  // variable a swap writes.
  template <class Moved>
  void sort_clique(Word* state, std::uint32_t c, Workspace& workspace, std::vector<Swap>* swaps, Moved&& moved) const;
  // Fills workspace.keys with clique c's rows of values and workspace.order with the rows sorted (stable); false
  // (and order untouched) when they are in order already.
  bool sort_rows(const Word* state, std::uint32_t c, Workspace& workspace) const;
  [[nodiscard]] std::uint32_t object_id(const std::string& name) const;
  [[nodiscard]] std::string operator_key(std::uint32_t op, const std::vector<std::uint32_t>& renaming) const;

  const CompiledTask& task_;
  IdleVariables idle_;
  std::vector<Pair> pairs_;
  std::vector<Clique> cliques_;  // the plain ones first, then the guarded ones
  std::uint32_t num_plain_cliques_ = 0;
  std::uint32_t num_member_hints_ = 0;
  // Per variable: the clique whose row holds it (a plain one before a guarded one), or none. A plain and a guarded
  // clique's rows may share variables (cave diving's identical divers and its tanks both hold "holding d t").
  std::vector<std::uint32_t> clique_of_var_;
  std::vector<std::uint32_t> guarded_clique_of_var_;  // per variable: the guarded clique whose row holds it, or none
  std::vector<std::uint32_t> value_tables_;
  // Per variable: the pairs whose swap it decides (their moves read or write it, or it is the variable of one
  // of their guards).
  std::vector<std::vector<std::uint32_t>> pairs_of_var_;
  std::vector<std::vector<std::uint32_t>> pairs_moving_var_;  // per variable: the pairs whose moves read or write it
  std::vector<std::vector<std::uint32_t>> vars_of_word_;
  // Per variable, the values reachable from each value in its domain transition graph (variables of at most
  // 64 values; larger ones count as fully reachable).
  std::vector<std::vector<std::uint64_t>> reachable_;
  std::vector<std::uint32_t> op_objects_begin_, op_objects_;  // per operator: the objects of its arguments
  std::vector<std::string> objects_;
  std::unordered_map<std::string, std::uint32_t> object_ids_;
  std::unordered_map<std::string, std::uint32_t> operator_index_;  // "name obj obj ..." -> operator
};

}  // namespace artiplan::search::detail
