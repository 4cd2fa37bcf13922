#pragma once
// The engines behind solve(), each a function of (compiled task, options, limits) returning an Outcome.

#include <string>
#include <vector>

#include "artiplan/search/search.hpp"
#include "search/engine_base.hpp"
#include "search/search_context.hpp"

namespace artiplan::search::detail {

/// Everything an engine run needs, built once per solve() call.
struct EngineInput {
  const CompiledTask& task;
  const SuccessorGenerator& generator;
  const SearchOptions& options;
  LimitGuard& guard;
  SearchContext& context;  ///< shared by every engine and stage of this solve() call
};

Outcome run_bfs(const EngineInput& in);
Outcome run_iw(const EngineInput& in, int max_width);
Outcome run_siw(const EngineInput& in, int max_width);
Outcome run_bfws(const EngineInput& in);
Outcome run_agenda(const EngineInput& in);
Outcome run_gbfs(const EngineInput& in, bool lazy);
/// A* (weight 1) or weighted A*, optionally bounded (states with g >= bound are pruned).
Outcome run_astar(const EngineInput& in, double weight, const std::string& heuristic,
                  std::int64_t cost_bound = std::numeric_limits<std::int64_t>::max());
/// LAMA's first iteration: lazy greedy search alternating hFF and landmark-count queues (see lama.hpp).
Outcome run_lama(const EngineInput& in);
Outcome run_auto(const EngineInput& in);
/// Keeps improving a first plan until the limit or optimality: LAMA's restarts (lazy weighted A* over hFF and
/// landmark count with weights 5, 3, 2, 1, each bounded by the best cost so far), then A* with LM-cut.
Outcome run_anytime(const EngineInput& in, Outcome first);

}  // namespace artiplan::search::detail
