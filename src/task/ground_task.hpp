#pragma once
// The grounded task before it becomes a Task: flat arrays over dense fact ids, plus what the mutex
// analysis needs to see of the lifted structure (each fact's predicate and arguments, via its atom).

#include <cstdint>
#include <functional>
#include <vector>

#include "artiplan/task/task.hpp"
#include "task/atom_table.hpp"
#include "task/lifted.hpp"

namespace artiplan::task::detail {

struct GroundTask {
  struct Effect {
    std::uint32_t cond_begin, cond_end;
    std::uint32_t add_begin, add_end;
    std::uint32_t del_begin, del_end;
  };
  struct Operator {
    std::uint32_t action;  // index into LiftedTask::actions
    std::uint32_t atom;    // the action's applicability atom: its arguments are the binding
    std::uint32_t pre_begin, pre_end;
    std::uint32_t add_begin, add_end;
    std::uint32_t del_begin, del_end;
    std::uint32_t effects_begin, effects_end;
    std::uint32_t maps_begin, maps_end;  // into map_lists; operators with equal lists share one range
    std::int64_t cost;
  };
  /// One conditional effect per pair (from, to): "when from: delete from, add to". The pairs of one map are
  /// the instances of one atom family (the atoms that differ only in the shifted arguments), at most one
  /// pair per `from`, and from != to. Grounded once per lifted effect and binding, shared by operators.
  struct FactMap {
    std::uint32_t pairs_begin, pairs_end;  // into map_pairs
  };
  struct Axiom {
    std::uint32_t body_begin, body_end;
    FactId head;
    std::uint32_t layer;
  };

  std::vector<std::uint32_t> fact_atom;  // fact -> atom in the table
  std::vector<bool> fact_derived;
  std::vector<Literal> literals;
  std::vector<FactId> lists;
  std::vector<Effect> effects;
  std::vector<Operator> operators;
  std::vector<Axiom> axioms;
  std::vector<std::pair<FactId, FactId>> map_pairs;
  std::vector<FactMap> fact_maps;
  std::vector<std::uint32_t> map_lists;  // fact map ids, sorted within each operator's range
  std::vector<FactId> initial;
  std::vector<Literal> goal;
  bool goal_impossible = false;
  std::uint32_t num_layers = 0;
  std::size_t relaxed_reachable_facts = 0;
  std::size_t static_facts = 0;
  std::size_t pruned_operators = 0;
  std::size_t duplicate_operators = 0;
};

struct InstantiateOptions {
  bool merge_duplicate_operators = true;
  bool value_maps = true;  ///< see GroundingOptions::value_maps
  /// Asked every few operators; instantiate() throws task::TimeLimitError once it returns true (see
  /// GroundingOptions::stop).
  std::function<bool()> stop;
};

/// Relaxed reachability and instantiation. Throws pddl::PddlError for non-stratifiable axioms and for
/// costs that cannot be evaluated.
GroundTask instantiate(const LiftedTask& lifted, AtomTable& table, const InstantiateOptions& options);

}  // namespace artiplan::task::detail
