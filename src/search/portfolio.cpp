// auto (a sequential portfolio) and the anytime mode.

#include <algorithm>
#include <cmath>

#include "search/engines.hpp"
#include "search/goal_agenda.hpp"

namespace artiplan::search::detail {

namespace {

/// Runs `run` with at most `seconds` of the remaining time (memory limit and statistics shared).
template <typename Run>
Outcome run_slice(const EngineInput& in, double seconds, Run run) {
  SearchOptions options = in.options;
  options.limits.time_seconds = std::min(seconds, in.guard.remaining());
  if (!(options.limits.time_seconds > 0)) {  // nothing left: do not even build the engine's heuristic
    Outcome none;
    none.status = Status::time_limit;
    return none;
  }
  LimitGuard guard(options.limits, in.options.observer, in.guard.statistics());
  const EngineInput slice{in.task, in.generator, options, guard, in.context};
  return run(slice);
}

bool stop(const Outcome& o) {
  return o.status == Status::solved || o.status == Status::memory_limit;
}

}  // namespace

Outcome run_auto(const EngineInput& in) {
  // A goal agenda of several stages means goals that must be reached in order: follow it first.
  const bool ordered_goals = goal_agenda(in.task).size() > 1;
  const double total = in.guard.remaining();
  Outcome o;
  o.status = Status::time_limit;
  if (!(total > 0)) return o;
  // A share of what is left for the next stage. Without a time limit the stages still need an end, or the first
  // would run forever on a task it cannot solve: they share a nominal budget, and only the last runs unbounded.
  constexpr double nominal_budget_seconds = 60;  // the limit the IPC sweep of docs/benchmarks.md ran with
  const auto slice = [&](double share) {
    const double left =
        std::isfinite(total) ? in.guard.remaining() : std::max(0.0, nominal_budget_seconds - in.guard.elapsed());
    return std::max(1.0, left * share);
  };
  if (ordered_goals) {
    o = run_slice(in, slice(0.3), [](const EngineInput& s) { return run_agenda(s); });
    o.engine = "agenda";
    if (stop(o) || (o.status == Status::unsolvable && o.complete)) return o;
  }
  o = run_slice(in, slice(0.5), [](const EngineInput& s) { return run_bfws(s); });
  o.engine = "bfws";
  if (stop(o) || (o.status == Status::unsolvable && o.complete)) return o;
  o = run_slice(in, in.guard.remaining(), [](const EngineInput& s) { return run_gbfs(s, true); });
  o.engine = "lazy-gbfs";
  if (o.status == Status::time_limit && in.guard.remaining() > 0) o.status = Status::time_limit;
  return o;
}

}  // namespace artiplan::search::detail
