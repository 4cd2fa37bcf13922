// auto: a portfolio whose stages take turns in growing slices (interleaving.hpp).

#include <algorithm>

#include "search/engines.hpp"
#include "search/interleaving.hpp"

namespace artiplan::search::detail {

namespace {

/// Runs the agenda on the calling thread for at most `seconds`: on ordered goals it usually solves the task
/// well inside that, and then no stage thread is started (a thread hand-off costs scheduler latency, which on a
/// loaded machine is more than solving a 20-joint articulated task).
Outcome agenda_first_slice(const EngineInput& in, double seconds) {
  SearchOptions options = in.options;
  options.limits.time_seconds = std::min(seconds, in.guard.remaining());
  LimitGuard guard(options.limits, in.options.observer, in.guard.statistics());
  const std::uint64_t expanded_before = in.guard.statistics().expanded;
  const EngineInput slice{in.task, in.generator, options, guard, in.context, in.settings};
  Outcome outcome = run_with_defaults("agenda", slice);
  outcome.engine = "agenda";
  StageStatistics stage;
  stage.engine = "agenda";
  stage.status = outcome.status;
  stage.turns = 1;
  stage.seconds = guard.elapsed();
  stage.expanded = in.guard.statistics().expanded - expanded_before;
  outcome.stages.push_back(stage);
  return outcome;
}

// A stage running the registered engine `name` with its default options.
Stage registered_stage(const char* name, double first_slice_seconds) {
  return {name, [name](const EngineInput& s) { return run_with_defaults(name, s); }, first_slice_seconds};
}

}  // namespace

Outcome run_auto(const EngineInput& in) {
  std::vector<Stage> stages;
  // A goal agenda of several stages means goals that must be reached in order (the conditional articulated
  // model): the agenda engine solves those fastest, so it runs first, alone, for a slice long enough for the
  // largest such tasks measured. If that is not enough it joins the
  // interleaved stages after lama, starting again (what its first slice found is not kept): on tasks whose
  // ordered goals are not an articulated object's (woodworking), lama's first turn then comes before the
  // agenda's second one (3 s to the plan where lama needs 0.01 s).
  Outcome first;
  bool agenda_joins = false;
  if (in.context.goal_agenda().size() > 1) {
    // The agenda's search grows with operators x stages (1000 joints at 30 degrees: 24 000 operators, 1000
    // stages, 1-4 s); the slice grows with it, so that the other stages' relaxed tasks are not built for
    // nothing on such tasks. It never takes more than half of a finite limit.
    const double work =
        static_cast<double>(in.task.operators.size()) * static_cast<double>(in.context.goal_agenda().size());
    const double slice = std::min(1.0 + 2e-7 * work, std::max(1.0, in.guard.remaining() / 2));
    first = agenda_first_slice(in, slice);
    const bool decided = first.status == Status::solved || first.status == Status::memory_limit ||
                         (first.status == Status::unsolvable && first.complete);
    if (decided || !(in.guard.remaining() > 0)) return first;
    agenda_joins = true;
  }
  stages.push_back(registered_stage("lama", 0.5));
  if (agenda_joins) stages.push_back(registered_stage("agenda", 2.0));
  // Where interchangeable spares can be picked up and put down (cave diving's air tanks), breadth-first search
  // over states with the spent ones forgotten (junk_objects.hpp) is small enough to finish: relaxed heuristics
  // cannot see that air runs out. Whether a task has such spares is known once the symmetry analysis has run,
  // which on large tasks takes a while: the stage asks on its first turn, after lama's, and ends at once without.
  stages.push_back({"bfs-junk",
                    [](const EngineInput& s) {
                      if (!s.context.object_symmetry().has_carried_spares()) {
                        Outcome skipped;
                        skipped.complete = false;
                        skipped.message = "no interchangeable spares to forget";
                        return skipped;
                      }
                      return run_with_options("bfs", s, {{"junk", true}});
                    },
                    2.0});
  // BFWS stores states up to swaps of interchangeable objects when the task has any: where a resource is
  // spread over many identical objects (cave diving's air tanks), the orderings of which object plays which
  // role are what exhausts plain search.
  stages.push_back({"bfws",
                    [](const EngineInput& s) {
                      if (s.context.object_symmetry().empty()) return run_with_defaults("bfws", s);
                      return run_with_options("bfws", s, {{"symmetry", true}});
                    },
                    0.5});
  stages.push_back(registered_stage("lazy-gbfs", 0.5));
  // Eager greedy search picks the best successor where the lazy searches commit to the first improving one;
  // that matters where such a commitment leads into dead ends the heuristic does not see (pathways, citycar).
  stages.push_back(registered_stage("gbfs", 0.5));
  Outcome outcome = run_interleaved(in, stages);
  outcome.stages.insert(outcome.stages.begin(), first.stages.begin(), first.stages.end());
  for (const StageStatistics& stage : outcome.stages)
    in.guard.message("auto: stage " + stage.engine + ": " + to_string(stage.status) + " after " +
                     std::to_string(stage.turns) + " turns, " + std::to_string(stage.seconds) + " s, " +
                     std::to_string(stage.expanded) + " expanded");
  return outcome;
}

}  // namespace artiplan::search::detail
