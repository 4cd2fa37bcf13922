#pragma once
// The optimal engine "astar-scp": A* with the saturated-cost-partitioned pattern databases of scp_heuristic.hpp.

#include <limits>

#include "search/engines.hpp"

namespace artiplan::search::detail {

/// Builds the heuristic under the run's time limit (memory: its budgets), then runs A*; the plan is optimal
/// (cost, or length when the task has no action costs). With a bound, only plans cheaper than it are sought
/// (states with g + h >= bound are pruned): `unsolvable` then proves that none exists.
Outcome run_astar_scp(const EngineInput& in, std::int64_t cost_bound = std::numeric_limits<std::int64_t>::max());

}  // namespace artiplan::search::detail
