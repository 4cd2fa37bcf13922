// The engines built on the best-first loop: gbfs (eager, lazy), A* and weighted A*, BFWS (the goal agenda is in
// goal_agenda.cpp).

#include <memory>

#include "search/best_first.hpp"
#include "search/engines.hpp"
#include "search/evaluators.hpp"

namespace artiplan::search::detail {

namespace {

// The heuristic, interrupted when the engine's time limit passes during an evaluation (one LM-cut or hFF value
// over tens of thousands of conditional effects can take longer than the rest of the budget).
std::unique_ptr<Heuristic> heuristic_for(const EngineInput& in, const std::string& name) {
  const bool unit_costs = !in.task.task.has_action_costs();
  // hFF reads the relaxed task every stage of this solve() shares; the others build their own.
  std::unique_ptr<Heuristic> heuristic =
      name == "ff" ? in.context.ff(unit_costs) : make_heuristic(name, in.task.task, unit_costs);
  if (heuristic) heuristic->set_interrupt(in.guard.interrupt());
  return heuristic;
}

Outcome no_heuristic(const std::string& name) {
  Outcome outcome;
  outcome.status = Status::unsupported;
  outcome.message = "unknown heuristic '" + name + "'";
  return outcome;
}

}  // namespace

Outcome run_gbfs(const EngineInput& in, bool lazy) {
  const std::string& name = in.settings.choice("heuristic");
  auto heuristic = heuristic_for(in, name);
  if (!heuristic) return no_heuristic(name);
  GreedyEvaluator evaluator(in.task, *heuristic);
  BestFirstConfig config;
  config.lazy = lazy;
  config.preferred_operators = in.settings.flag("preferred-operators");
  config.goal_test_at_generation = !lazy;
  if (in.settings.flag_or("symmetry", false)) config.symmetry = &in.context.object_symmetry();
  config.type_based = in.settings.flag("type-based");
  BestFirstSearch search(in.task, in.generator, in.options, in.guard, evaluator, config);
  return search.run();
}

Outcome run_astar(const EngineInput& in, double weight, const std::string& name, std::int64_t cost_bound) {
  auto heuristic = heuristic_for(in, name);
  if (!heuristic) return no_heuristic(name);
  AStarEvaluator evaluator(in.task, *heuristic, weight);
  BestFirstConfig config;
  config.reopen = true;
  config.cost_bound = cost_bound;
  BestFirstSearch search(in.task, in.generator, in.options, in.guard, evaluator, config);
  return search.run();
}

Outcome run_bfws(const EngineInput& in) {
  std::unique_ptr<Heuristic> ff = heuristic_for(in, "ff");
  WidthEvaluator evaluator(in.task, 2, initial_relaxed_plan_atoms(in.task, ff.get()));
  BestFirstConfig config;
  config.goal_test_at_generation = true;
  if (in.settings.flag("symmetry")) config.symmetry = &in.context.object_symmetry();
  BestFirstSearch search(in.task, in.generator, in.options, in.guard, evaluator, config);
  return search.run();
}

}  // namespace artiplan::search::detail
