#pragma once
// Plan improvement by plan-neighbourhood graph search (after Nakhost & Müller, ICAPS 2010): the states within
// d steps of the states a plan visits span a graph that contains the plan; its cheapest path from the initial
// state to a goal state is a plan no worse than the given one, and a better one wherever the plan made a detour
// that a few other operators avoid. Rounds repeat on each better plan, and the neighbourhood widens (d = 1, 2,
// ...) when a round finds nothing, as long as the work budget allows the next, wider round.

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include "search/engines.hpp"

namespace artiplan::search::detail {

struct ImprovementBudget {
  /// Successor computations over all rounds. A round whose estimated work exceeds what is left is not started,
  /// and one that runs over stops (its result is dropped): the budget bounds the time spent.
  std::uint64_t max_generated = 1'000'000;
  int max_distance = 3;
  /// Wall-clock seconds for all rounds: a round predicted (from the rate of the earlier ones) to end later is not
  /// started, and one that runs over stops.
  double max_seconds = std::numeric_limits<double>::infinity();
  /// Distances beyond this one only once a round has found a better plan: a plan that no neighbourhood this
  /// narrow improves is taken to be good, which saves the wider rounds' cost.
  int max_distance_without_gain = std::numeric_limits<int>::max();
};

/// Replaces `plan` (of cost `cost`) by cheaper plans while the budget and the limits allow; calls `on_better`
/// after each replacement. Returns the limit that stopped it (time or memory), nullopt otherwise. The plan must
/// be applicable from the initial state and reach the goal.
std::optional<Status> improve_plan(const EngineInput& in, std::vector<std::uint32_t>& plan, std::int64_t& cost,
                                   const ImprovementBudget& budget, const std::function<void()>& on_better = {});

}  // namespace artiplan::search::detail
