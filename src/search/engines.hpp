#pragma once
// The engines behind solve(), each a function of (compiled task, options, limits) returning an Outcome.

#include <string>
#include <vector>

#include "artiplan/search/search.hpp"
#include "search/engine_base.hpp"

namespace artiplan::search::detail {

/// Everything an engine run needs, built once per solve() call.
struct EngineInput {
  const CompiledTask& task;
  const SuccessorGenerator& generator;
  const SearchOptions& options;
  LimitGuard& guard;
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
Outcome run_auto(const EngineInput& in);
/// Keeps improving a first plan (bounded weighted A* with falling weights) until the limit or optimality.
Outcome run_anytime(const EngineInput& in, Outcome first);

/// The heuristic name an engine uses when options.heuristic is empty.
std::string default_heuristic(const std::string& engine);

}  // namespace artiplan::search::detail
