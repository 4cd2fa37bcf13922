#include "search/breadth_first.hpp"

#include <memory>

namespace artiplan::search::detail {

BreadthFirstSearch::BreadthFirstSearch(const CompiledTask& task, const SuccessorGenerator& generator,
                                       const SearchOptions& options, LimitGuard& guard, int width, GoalTest goal)
    : SearchBase(task, generator, options, guard), width_(width), goal_(std::move(goal)) {}

Outcome BreadthFirstSearch::run(const Word* start) {
  Outcome outcome;
  std::unique_ptr<NoveltyTable> novelty;
  if (width_ > 0) novelty = std::make_unique<NoveltyTable>(task_, width_);
  std::uint64_t novelty_pruned = 0;

  const StateId root = add_root(start);
  if (root == no_state) {
    outcome.message = "the pruner rejects the initial state";
    return outcome;
  }
  if (novelty) novelty->evaluate(0, registry_.get(root));
  ++stats_.evaluated;
  auto finish = [&](StateId goal) {
    outcome.status = Status::solved;
    outcome.plan = extract_plan(goal);
    outcome.cost = plan_cost(outcome.plan);
    const Word* s = registry_.get(goal);
    goal_state_.assign(s, s + registry_.words());
  };
  if (goal_(registry_.get(root))) {
    finish(root);
    return outcome;
  }
  std::vector<StateId> queue{root};  // FIFO over ids: a growing array with a read position
  std::size_t head = 0;
  while (head < queue.size()) {
    if (auto limit = guard_.check(
            [&] { return base_memory_bytes() + queue.capacity() * 4 + (novelty ? novelty->memory_bytes() : 0); })) {
      outcome.status = *limit;
      return outcome;
    }
    const StateId state = queue[head++];
    ++stats_.expanded;
    collect_applicable(registry_.get(state));
    for (std::uint32_t op : applicable_) {
      bool is_new = false;
      const StateId next = generate(state, op, is_new);
      if (next == no_state || !is_new) continue;
      set_node(next, state, op, g_[state] + op_cost(op));
      if (novelty) {
        const Word* child_words = registry_.get(next);
        NoveltyTable::changed_variables(task_, registry_.get(state), child_words, changed_);
        ++stats_.evaluated;
        if (novelty->evaluate(0, child_words, &changed_) > width_) {
          ++novelty_pruned;
          continue;
        }
      }
      if (goal_(registry_.get(next))) {
        finish(next);
        return outcome;
      }
      queue.push_back(next);
    }
  }
  outcome.status = Status::unsolvable;
  outcome.complete = novelty_pruned == 0;
  outcome.message = outcome.complete
                        ? "the search space is exhausted: no plan exists"
                        : "IW(" + std::to_string(width_) + ") found no plan (it prunes states, so this is not a proof)";
  return outcome;
}

}  // namespace artiplan::search::detail
