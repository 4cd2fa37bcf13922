#pragma once
// The optimal engine "astar-scp": A* with the saturated-cost-partitioned pattern databases of scp_heuristic.hpp.

#include "search/engines.hpp"

namespace artiplan::search::detail {

/// Builds the heuristic under the run's time limit (memory: its budgets), then runs A*; the plan is optimal
/// (cost, or length when the task has no action costs).
Outcome run_astar_scp(const EngineInput& in);

}  // namespace artiplan::search::detail
