// bfs, IW(k) and serialised IW: one breadth-first loop, with or without novelty pruning, with goal tests that
// ask either for the goal or for one more goal than the state the subsearch started from.

#include "search/breadth_first.hpp"
#include "search/engines.hpp"

namespace artiplan::search::detail {

Outcome run_bfs(const EngineInput& in) {
  BreadthFirstSearch search(in.task, in.generator, in.options, in.guard, 0,
                            [&](const Word* s) { return in.task.is_goal(s); });
  // Breadth-first search reads nothing but applicable operators and the goal, so idle variables can go too.
  // Junk objects are looked for among interchangeable ones, so junk pruning implies symmetry.
  const bool junk = in.settings.flag("junk");
  bool prunes = false;
  if (junk || in.settings.flag("symmetry")) {  // the analysis costs time on large tasks: only when asked for
    const ObjectSymmetry& symmetry = in.context.object_symmetry();
    prunes = junk && symmetry.watches_junk();
    search.use_symmetry(&symmetry, prunes ? IdleVariables::Clearing::idle_and_junk : IdleVariables::Clearing::idle);
  }
  std::vector<Word> initial(in.task.layout.words());
  Transition(in.task).initial_state(initial.data());
  Outcome outcome = search.run(initial.data());
  if (prunes && outcome.status == Status::unsolvable) {
    outcome.complete = false;
    outcome.message = "no plan found with junk objects pruned (pruning them is incomplete, so this is not a proof)";
  }
  return outcome;
}

Outcome run_iw(const EngineInput& in, int max_width) {
  std::vector<Word> initial(in.task.layout.words());
  Transition(in.task).initial_state(initial.data());
  Outcome last;
  for (int k = 1; k <= max_width; ++k) {
    BreadthFirstSearch search(in.task, in.generator, in.options, in.guard, k,
                              [&](const Word* s) { return in.task.is_goal(s); });
    last = search.run(initial.data());
    if (last.status != Status::unsolvable || last.complete) return last;
  }
  return last;
}

Outcome run_siw(const EngineInput& in, int max_width) {
  std::vector<Word> current(in.task.layout.words());
  Transition(in.task).initial_state(current.data());
  Outcome total;
  total.status = Status::solved;
  while (!in.task.is_goal(current.data())) {
    const std::uint32_t unmet = in.task.unsatisfied_goals(current.data());
    Outcome step;
    std::vector<Word> reached;
    for (int k = 1; k <= max_width; ++k) {
      BreadthFirstSearch search(in.task, in.generator, in.options, in.guard, k,
                                [&](const Word* s) { return in.task.unsatisfied_goals(s) < unmet; });
      step = search.run(current.data());
      if (step.status == Status::solved) {
        reached = search.goal_state();
        break;
      }
      if (step.status != Status::unsolvable) return step;  // a limit
    }
    if (step.status != Status::solved) {
      step.complete = false;
      step.message = "SIW(" + std::to_string(max_width) + ") found no way to achieve another goal (" +
                     std::to_string(unmet) + " left; SIW is incomplete, so this is not a proof)";
      return step;
    }
    total.plan.insert(total.plan.end(), step.plan.begin(), step.plan.end());
    current = reached;
  }
  total.cost = plan_cost(in.task, total.plan);
  return total;
}

}  // namespace artiplan::search::detail
