#pragma once
// Generalized Dijkstra over a RelaxedTask: the cost of every proposition under hmax (a rule costs its most
// expensive precondition plus its cost) or hadd (the sum of its preconditions plus its cost), with the best
// supporter of each proposition and, for hmax, each rule's precondition choice function (the precondition
// reached last). All buffers are sized once; run() does not allocate once the queue has warmed up.

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "artiplan/search/heuristic.hpp"
#include "search/heuristics/radix_heap.hpp"
#include "search/heuristics/relaxed_task.hpp"

namespace artiplan::search::heuristics {

inline constexpr std::int64_t unreached = std::numeric_limits<std::int64_t>::max();

enum class Combine { max, sum };

class RelaxedExploration {
 public:
  /// `interrupt` (may be null) is polled once per settled proposition; see Heuristic::set_interrupt().
  explicit RelaxedExploration(const RelaxedTask& task, Heuristic::Interrupt* interrupt = nullptr);

  /// Explores from `holding` (the propositions true in the state) with the given operator costs, until nothing is
  /// left or, with `stop_at_goal`, until the goal proposition is settled. Returns the goal's cost, or `unreached`
  /// (also when the interrupt fired: the caller tells the two apart by the interrupt).
  std::int64_t run(std::span<const PropId> holding, std::span<const std::int64_t> operator_costs, Combine combine,
                   bool stop_at_goal = true);

  /// Final for propositions settled before the run stopped (with stop_at_goal: all the goal depends on).
  [[nodiscard]] std::int64_t cost(PropId p) const { return props_[p].cost; }
  /// The rule that reached p at its cost; no_id for a proposition that held in the state (or was not reached).
  [[nodiscard]] RuleId supporter(PropId p) const { return props_[p].supporter; }
  /// Whether every precondition of rule r was reached during the last run.
  [[nodiscard]] bool fired(RuleId r) const { return remaining_[r] == 0; }
  /// The cost at which r reaches its effects (valid when fired(r)).
  [[nodiscard]] std::int64_t reach_cost(RuleId r, std::span<const std::int64_t> operator_costs) const {
    return value_[r] + rule_cost(r, operator_costs);
  }
  /// With Combine::max, a precondition of r of maximal cost (valid when fired(r)).
  [[nodiscard]] PropId pcf(RuleId r) const { return pcf_[r]; }
  /// The rule's cost under the costs of the last run.
  [[nodiscard]] std::int64_t rule_cost(RuleId r, std::span<const std::int64_t> operator_costs) const {
    const std::uint32_t payer = task_.cost_operator(r);
    return payer == no_id ? 0 : operator_costs[payer];
  }

 private:
  template <Combine combine>
  std::int64_t explore(std::span<const PropId> holding, std::span<const std::int64_t> operator_costs,
                       bool stop_at_goal);

  struct PropState {
    std::int64_t cost;
    RuleId supporter;
  };

  const RelaxedTask& task_;
  Heuristic::Interrupt* interrupt_;
  std::vector<PropState> props_;
  // Per rule, in separate arrays: the consumer loop touches only `remaining` until a rule fires, and a dense
  // array of it stays in cache on tasks of tens of thousands of rules (settlers). `value` is the sum of the
  // preconditions' costs (hadd) or the last, most expensive one (hmax, set when the rule fires); `pcf` is set
  // when the rule fires.
  std::vector<std::uint32_t> remaining_;
  std::vector<std::int64_t> value_;
  std::vector<PropId> pcf_;
  RadixHeap queue_;
};

}  // namespace artiplan::search::heuristics
