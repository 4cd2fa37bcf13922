// auto: a portfolio whose stages take turns in growing slices (interleaving.hpp).

#include "search/engines.hpp"
#include "search/interleaving.hpp"

namespace artiplan::search::detail {

Outcome run_auto(const EngineInput& in) {
  std::vector<Stage> stages;
  // A goal agenda of several stages means goals that must be reached in order (the conditional articulated
  // model): the agenda engine solves those fastest, so it goes first with a first slice long enough for the
  // largest such tasks measured (50 joints at 30 degrees: 0.7 s).
  if (in.context.goal_agenda().size() > 1)
    stages.push_back({"agenda", [](const EngineInput& s) { return run_agenda(s); }, 1.0});
  stages.push_back({"lama", [](const EngineInput& s) { return run_lama(s); }, 0.5});
  stages.push_back({"bfws", [](const EngineInput& s) { return run_bfws(s); }, 0.5});
  stages.push_back({"lazy-gbfs", [](const EngineInput& s) { return run_gbfs(s, true); }, 0.5});
  Outcome outcome = run_interleaved(in, stages);
  for (const StageStatistics& stage : outcome.stages)
    in.guard.message("auto: stage " + stage.engine + ": " + to_string(stage.status) + " after " +
                     std::to_string(stage.turns) + " turns, " + std::to_string(stage.seconds) + " s, " +
                     std::to_string(stage.expanded) + " expanded");
  return outcome;
}

}  // namespace artiplan::search::detail
