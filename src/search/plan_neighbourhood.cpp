#include "search/plan_neighbourhood.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <queue>
#include <string>
#include <utility>

namespace artiplan::search::detail {

namespace {

/// One round: the neighbourhood of one plan at one distance, then the cheapest path through it.
class NeighbourhoodSearch final : public SearchBase {
 public:
  using SearchBase::SearchBase;
  enum class Result { improved, no_better, over_budget, limit };

  struct Work {
    std::uint64_t generated = 0;
    std::vector<std::uint64_t> layer_sizes;  // states first found at distance 0 (the plan's), 1, 2, ...
  };

  /// Stops (over_budget) after `budget` successor computations or at `deadline`.
  Result run(const std::vector<std::uint32_t>& plan, std::int64_t cost, int distance, std::uint64_t budget,
             Clock::time_point deadline, std::vector<std::uint32_t>& better, Work& work) {
    const std::uint64_t start = stats_.generated;
    std::uint64_t next_clock_read = 0;
    auto over = [&] {
      work.generated = stats_.generated - start;
      if (work.generated > budget) return true;
      if (work.generated < next_clock_read) return false;
      next_clock_read = work.generated + 4096;
      return Clock::now() > deadline;
    };
    transition_.initial_state(scratch_.data());
    const StateId root = add_root(scratch_.data());
    if (root == no_state) return Result::no_better;
    std::vector<StateId> frontier{root};
    // Per state of the plan, the cost at which the plan reaches it last and the steps that follow from there.
    std::vector<std::int64_t> plan_g{0};
    std::vector<std::uint32_t> plan_rest{0};
    StateId state = root;
    std::int64_t reached_g = 0;
    for (std::uint32_t i = 0; i < plan.size(); ++i) {
      bool is_new = false;
      const StateId next = generate(state, plan[i], is_new);
      if (next == no_state) return Result::no_better;  // the pruner rejects a state of the plan: leave it be
      if (is_new) frontier.push_back(next);
      reached_g += op_cost(plan[i]);
      if (next >= plan_g.size()) {
        plan_g.resize(next + 1, -1);
        plan_rest.resize(next + 1, 0);
      }
      plan_g[next] = reached_g;
      plan_rest[next] = i + 1;
      state = next;
    }
    work.layer_sizes.assign(1, frontier.size());

    // The neighbourhood: breadth-first from all the plan's states at once, `distance` layers deep. Every state
    // the registry holds is in it, and nothing else.
    std::vector<StateId> next_frontier;
    for (int depth = 1; depth <= distance; ++depth) {
      next_frontier.clear();
      for (StateId x : frontier) {
        if (auto limit = guard_.check([this] { return base_memory_bytes(); })) {
          limit_ = limit;
          return Result::limit;
        }
        generator_.applicable(registry_.get(x), applicable_);
        for (std::uint32_t op : applicable_) {
          bool is_new = false;
          const StateId next = generate(x, op, is_new);
          if (next != no_state && is_new) next_frontier.push_back(next);
        }
        if (over()) return Result::over_budget;
      }
      work.layer_sizes.push_back(next_frontier.size());
      frontier.swap(next_frontier);
    }

    // The cheapest paths through it (Dijkstra), only along paths cheaper than the plan, until one reaches a goal or
    // a state of the plan more cheaply than the plan does (a shortcut: the plan's remaining steps follow).
    std::vector<std::int64_t> best(registry_.size(), std::numeric_limits<std::int64_t>::max());
    using Item = std::pair<std::int64_t, StateId>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    best[root] = 0;
    open.push({0, root});
    while (!open.empty()) {
      const auto [g, x] = open.top();
      open.pop();
      if (g != best[x]) continue;
      const bool shortcut = x < plan_g.size() && plan_g[x] > g;
      if (shortcut || task_.is_goal(registry_.get(x))) {
        better = extract_plan(x);  // g < cost: nothing at or above the plan's cost is queued
        if (shortcut) better.insert(better.end(), plan.begin() + plan_rest[x], plan.end());
        return Result::improved;
      }
      if (auto limit = guard_.check([&] { return base_memory_bytes() + best.capacity() * 8; })) {
        limit_ = limit;
        return Result::limit;
      }
      generator_.applicable(registry_.get(x), applicable_);
      for (std::uint32_t op : applicable_) {
        const std::int64_t next_g = g + op_cost(op);
        if (next_g >= cost) continue;
        transition_.apply(registry_.get(x), op, scratch_.data());
        ++stats_.generated;
        const StateId y = registry_.find(scratch_.data());
        if (y == no_state || next_g >= best[y]) continue;
        best[y] = next_g;
        set_node(y, x, op, next_g);
        open.push({next_g, y});
      }
      if (over()) return Result::over_budget;
    }
    over();
    return Result::no_better;
  }

  [[nodiscard]] std::optional<Status> limit() const { return limit_; }

 private:
  std::optional<Status> limit_;
};

/// Successor computations of a round at distance 1 around a plan: its states, each with its successors and
/// theirs (the branching factor taken at the initial state).
double first_round_estimate(const EngineInput& in, std::size_t plan_size) {
  std::vector<Word> initial(in.task.layout.words());
  Transition(in.task).initial_state(initial.data());
  std::vector<std::uint32_t> ops;
  in.generator.applicable(initial.data(), ops);
  const double branching = static_cast<double>(ops.size());
  return static_cast<double>(plan_size + 1) * branching * (branching + 1);
}

/// The next, wider round: this one's work times the growth of its last layer.
double wider_round_estimate(const NeighbourhoodSearch::Work& work) {
  const std::vector<std::uint64_t>& layers = work.layer_sizes;
  const std::size_t n = layers.size();
  const double growth =
      n < 2 ? 1.0 : static_cast<double>(layers[n - 1]) / static_cast<double>(std::max<std::uint64_t>(1, layers[n - 2]));
  return static_cast<double>(work.generated) * std::max(1.0, growth);
}

}  // namespace

std::optional<Status> improve_plan(const EngineInput& in, std::vector<std::uint32_t>& plan, std::int64_t& cost,
                                   const ImprovementBudget& budget, const std::function<void()>& on_better) {
  if (plan.empty() || cost <= 0) return std::nullopt;
  const Clock::time_point start = Clock::now();
  const Clock::time_point deadline =
      budget.max_seconds >= 1e9
          ? Clock::time_point::max()
          : start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(budget.max_seconds));
  std::uint64_t left = budget.max_generated, done = 0;
  int distance = 1;
  double estimate = first_round_estimate(in, plan.size());
  std::vector<std::uint32_t> better;
  bool gained = false;
  auto fits_in_time = [&] {
    if (deadline == Clock::time_point::max() || done == 0) return true;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    return elapsed + estimate * elapsed / static_cast<double>(done) <= budget.max_seconds;
  };
  while (distance <= budget.max_distance && estimate <= static_cast<double>(left) && fits_in_time()) {
    NeighbourhoodSearch search(in.task, in.generator, in.options, in.guard);
    NeighbourhoodSearch::Work work;
    const auto result = search.run(plan, cost, distance, left, deadline, better, work);
    left -= std::min(left, work.generated);
    done += work.generated;
    if (result == NeighbourhoodSearch::Result::limit) return search.limit();
    if (result == NeighbourhoodSearch::Result::over_budget) break;
    if (result == NeighbourhoodSearch::Result::improved) {
      const std::int64_t better_cost = plan_cost(in.task, better);
      in.guard.message("plan improvement: cost " + std::to_string(cost) + " -> " + std::to_string(better_cost) +
                       " (states within " + std::to_string(distance) + " step" + (distance > 1 ? "s" : "") +
                       " of the plan)");
      plan.swap(better);
      cost = better_cost;
      if (on_better) on_better();
      gained = true;
      estimate = static_cast<double>(work.generated);  // the same distance again, around the new plan
      continue;
    }
    if (!gained && distance >= budget.max_distance_without_gain) break;
    ++distance;
    estimate = wider_round_estimate(work);
  }
  return std::nullopt;
}

}  // namespace artiplan::search::detail
