#include "search/optimal/astar_scp.hpp"

#include <algorithm>

#include "search/best_first.hpp"
#include "search/evaluators.hpp"
#include "search/optimal/scp_heuristic.hpp"

namespace artiplan::search::detail {

Outcome run_astar_scp(const EngineInput& in, std::int64_t cost_bound) {
  optimal::ScpOptions options;
  if (in.options.limits.memory_mib > 0) {
    // A quarter of the memory limit for the transitions held while building (12 bytes each, with slack).
    const std::size_t bytes = in.options.limits.memory_mib * (std::size_t{1} << 20) / 4;
    options.max_transitions = std::min(options.max_transitions, bytes / 16);
    options.patterns.max_total_states = std::min(options.patterns.max_total_states, bytes / 32);
  }
  optimal::ScpHeuristic heuristic(in.task, !in.task.task.has_action_costs(), options);
  heuristic.set_interrupt(in.guard.interrupt());
  if (!heuristic.build()) {
    Outcome outcome;
    outcome.status = Status::time_limit;
    outcome.message = "time limit reached while building the pattern databases";
    return outcome;
  }
  in.guard.message("astar-scp: " + heuristic.summary().describe());
  in.guard.retained_bytes += heuristic.memory_bytes();
  AStarEvaluator evaluator(in.task, heuristic, 1.0, cost_bound);
  BestFirstConfig config;
  config.reopen = true;
  config.cost_bound = cost_bound;
  BestFirstSearch search(in.task, in.generator, in.options, in.guard, evaluator, config);
  Outcome outcome = search.run();
  in.guard.retained_bytes -= heuristic.memory_bytes();
  return outcome;
}

}  // namespace artiplan::search::detail
