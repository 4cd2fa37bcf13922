#pragma once
// Stages that take turns under one time limit: each stage runs on a thread of its own, but only one runs at a
// time, so the stages behave as coroutines. A stage runs until its slice is over (its LimitGuard pauses it at the
// next limit check), then the next stage gets its turn; slices grow geometrically from round to round, so no
// stage waits for another's fixed budget and a stage that solves the task in t seconds is reached after at
// most about (number of stages) × 2t. Every stage keeps its state (open lists, registry, heuristics) between
// its turns. A stage that solves the task, or proves it unsolvable, ends the run; the others are stopped (their
// checks report time_limit and they unwind) and joined. A stage that runs out of memory ends and frees its data,
// and the others go on.

#include <functional>
#include <string>
#include <vector>

#include "search/engines.hpp"

namespace artiplan::search::detail {

struct Stage {
  std::string name;
  std::function<Outcome(const EngineInput&)> run;
  double first_slice_seconds = 0.5;
};

/// Runs the stages in turns (round r gives stage i first_slice_seconds_i × growth^r) until one solves the task
/// or proves it unsolvable, the time runs out, or every stage has ended. The outcome is the winner's, else the
/// most telling failure (time limit, then memory limit, then the others), with `engine` set to the stage name
/// and `stages` listing what each started stage did.
Outcome run_interleaved(const EngineInput& in, const std::vector<Stage>& stages, double growth = 2.0);

}  // namespace artiplan::search::detail
