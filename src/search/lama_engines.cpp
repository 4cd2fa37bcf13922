// The engines built on LamaSearch: `lama` (its first, greedy iteration) and the anytime restarts.

#include <memory>

#include "search/engines.hpp"
#include "search/lama.hpp"
#include "search/optimal/astar_scp.hpp"
#include "search/plan_neighbourhood.hpp"

namespace artiplan::search::detail {

namespace {

std::unique_ptr<Heuristic> ff_for(const EngineInput& in, bool unit_costs) {
  std::unique_ptr<Heuristic> ff = in.context.ff(unit_costs);
  ff->set_interrupt(in.guard.interrupt());
  return ff;
}

Outcome with_status(Status status, std::string message = {}) {
  Outcome outcome;
  outcome.status = status;
  outcome.message = std::move(message);
  return outcome;
}

}  // namespace

Outcome run_lama(const EngineInput& in) {
  // The first iteration ignores action costs (as LAMA's does): it is for finding a plan fast.
  std::unique_ptr<Heuristic> ff = ff_for(in, true);
  const landmarks::LandmarkGraph& graph = in.context.landmark_graph(in.guard.interrupt());
  if (in.guard.expired()) return with_status(Status::time_limit);
  if (graph.unreachable_landmark())
    return with_status(Status::unsolvable, "a landmark is unreachable even in the delete relaxation: no plan exists");
  landmarks::LandmarkCount count(in.task, graph, true);
  LamaConfig config;
  config.preferred_operators = in.settings.flag("preferred-operators");
  config.landmark_preferred = in.settings.flag("landmark-preferred");
  config.type_based = in.settings.flag("type-based");
  LamaSearch search(in.task, in.generator, in.options, in.guard, *ff, graph.size() > 0 ? &count : nullptr, config);
  return search.run();
}

Outcome run_anytime(const EngineInput& in, Outcome first) {
  Outcome best = std::move(first);
  Observer* observer = in.options.observer;
  if (observer != nullptr) observer->on_plan(best.plan, best.cost);
  auto improve = [&](Outcome next) {
    if (next.status == Status::solved && next.cost < best.cost) {
      next.engine = best.engine;
      best = std::move(next);
      if (observer != nullptr) observer->on_plan(best.plan, best.cost);
      return true;
    }
    return next.status != Status::time_limit && next.status != Status::memory_limit;
  };
  // First the neighbourhood of the plan (plan_neighbourhood.hpp), widened while it pays, for at most a quarter of
  // the time left: it repairs detours cheaply; the searches below get the rest.
  ImprovementBudget neighbourhood{20'000'000, 4, in.guard.remaining() / 4};
  if (improve_plan(in, best.plan, best.cost, neighbourhood, [&] {
        if (observer != nullptr) observer->on_plan(best.plan, best.cost);
      }))
    return best;
  // On tasks with conditional effects, A* with astar-scp's pattern databases, bounded by the best cost, for half
  // the time left: its heuristic keeps the conditional effects that LM-cut's relaxation drops, and a run that
  // ends within its share either finds an optimal plan or proves the best one optimal.
  if ((!in.task.effects.empty() || !in.task.shifts.empty()) && in.guard.remaining() > 0) {
    Limits share = in.options.limits;
    share.time_seconds = in.guard.remaining() / 2;
    LimitGuard guard(share, observer, in.guard.statistics());
    guard.retained_bytes = in.guard.retained_bytes;
    const EngineSettings astar_scp_defaults;  // astar-scp declares no options
    const EngineInput bounded{in.task, in.generator, in.options, guard, in.context, astar_scp_defaults};
    Outcome last = run_astar_scp(bounded, best.cost);
    const bool optimal = last.status == Status::solved || last.status == Status::unsolvable;
    improve(std::move(last));
    if (optimal) {
      in.guard.message("anytime: no plan cheaper than " + std::to_string(best.cost) + " exists (proven optimal)");
      return best;
    }
  }
  const bool unit_costs = !in.task.task.has_action_costs();
  std::unique_ptr<Heuristic> ff = ff_for(in, unit_costs);
  const landmarks::LandmarkGraph& graph = in.context.landmark_graph(in.guard.interrupt());
  landmarks::LandmarkCount count(in.task, graph, unit_costs);
  // LAMA's restarts: lazy weighted A* with falling weights, each bounded by the best cost so far and reopening
  // states reached more cheaply; a bound keeps every later plan strictly cheaper.
  bool go_on = true;
  for (double w : {5.0, 3.0, 2.0, 1.0}) {
    if (!go_on || in.guard.remaining() <= 0) break;
    LamaConfig config;
    config.weight = w;
    config.reopen = true;
    config.cost_bound = best.cost;
    config.preferred_operators = in.settings.flag_or("preferred-operators", true);
    config.landmark_preferred = in.settings.flag_or("landmark-preferred", LamaConfig{}.landmark_preferred);
    config.type_based = false;  // measured for the first, greedy plan only; the restarts search as before
    LamaSearch search(in.task, in.generator, in.options, in.guard, *ff, graph.size() > 0 ? &count : nullptr, config);
    go_on = improve(search.run());
  }
  // Then A* with an admissible heuristic: when it exhausts the states below the bound, the best plan is optimal.
  if (go_on && in.guard.remaining() > 0) {
    Outcome last = run_astar(in, 1.0, "lmcut", best.cost);
    const bool proof = last.status == Status::unsolvable;
    improve(std::move(last));
    if (proof)
      in.guard.message("anytime: no plan cheaper than " + std::to_string(best.cost) + " exists (proven optimal)");
  }
  best.status = Status::solved;
  return best;
}

}  // namespace artiplan::search::detail
