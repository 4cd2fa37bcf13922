#include "search/heuristics/relaxed_exploration.hpp"

#include <algorithm>

namespace artiplan::search::heuristics {

RelaxedExploration::RelaxedExploration(const RelaxedTask& task, Heuristic::Interrupt* interrupt)
    : task_(task),
      interrupt_(interrupt),
      props_(task.num_props()),
      remaining_(task.num_rules()),
      value_(task.num_rules()),
      pcf_(task.num_rules()) {}

std::int64_t RelaxedExploration::run(std::span<const PropId> holding, std::span<const std::int64_t> operator_costs,
                                     Combine combine, bool stop_at_goal) {
  return combine == Combine::max ? explore<Combine::max>(holding, operator_costs, stop_at_goal)
                                 : explore<Combine::sum>(holding, operator_costs, stop_at_goal);
}

template <Combine combine>
std::int64_t RelaxedExploration::explore(std::span<const PropId> holding, std::span<const std::int64_t> operator_costs,
                                         bool stop_at_goal) {
  std::fill(props_.begin(), props_.end(), PropState{unreached, no_id});
  const std::span<const std::uint32_t> counts = task_.precondition_counts();
  std::copy(counts.begin(), counts.end(), remaining_.begin());
  if constexpr (combine == Combine::sum) std::fill(value_.begin(), value_.end(), 0);
  queue_.clear();
  for (PropId p : holding) {
    if (props_[p].cost == 0) continue;
    props_[p].cost = 0;
    queue_.push(0, p);
  }
  const PropId goal = task_.goal_prop();
  while (!queue_.empty()) {
    const auto [key, p] = queue_.pop();
    const auto cost = static_cast<std::int64_t>(key);
    if (cost > props_[p].cost) continue;  // a stale entry: p was reached more cheaply since
    if (p == goal && stop_at_goal) break;
    if (interrupt_ != nullptr && interrupt_->poll()) return unreached;
    for (RuleId r : task_.consumers(p)) {
      if constexpr (combine == Combine::sum) value_[r] += cost;
      if (--remaining_[r] != 0) continue;
      // Settled in non-decreasing order: for hmax the latest precondition is the most expensive.
      if constexpr (combine == Combine::max) value_[r] = cost;
      pcf_[r] = p;
      const std::uint32_t payer = task_.cost_operator(r);
      const std::int64_t reached = value_[r] + (payer == no_id ? 0 : operator_costs[payer]);
      for (PropId q : task_.effects(r)) {
        PropState& target = props_[q];
        if (reached < target.cost) {
          target.cost = reached;
          target.supporter = r;
          queue_.push(static_cast<RadixHeap::Key>(reached), q);
        }
      }
    }
  }
  return props_[goal].cost;
}

}  // namespace artiplan::search::heuristics
