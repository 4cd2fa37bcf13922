// blind and goalcount: heuristics that look only at the goal.

#include <algorithm>
#include <vector>

#include "search/heuristics/factories.hpp"

namespace artiplan::search::heuristics {

namespace {

// Counts the goal literals that the state violates, with a reusable fact mark array.
class GoalChecker {
 public:
  explicit GoalChecker(const task::Task& task)
      : goal_(task.goal().begin(), task.goal().end()), marks_(task.num_facts()) {}

  std::int64_t unsatisfied(std::span<const task::FactId> true_facts) {
    for (task::FactId f : true_facts) marks_[f] = 1;
    std::int64_t count = 0;
    for (const task::Literal& l : goal_)
      if ((marks_[l.fact] != 0) != l.positive) ++count;
    for (task::FactId f : true_facts) marks_[f] = 0;
    return count;
  }

 private:
  std::vector<task::Literal> goal_;
  std::vector<std::uint8_t> marks_;
};

class BlindHeuristic final : public Heuristic {
 public:
  BlindHeuristic(const task::Task& task, bool unit_costs) : goal_(task) {
    if (task.num_operators() == 0) return;
    cheapest_ = unit_costs ? 1 : std::max<std::int64_t>(0, task.op(0).cost);
    for (task::OperatorId o = 1; o < task.num_operators() && !unit_costs; ++o)
      cheapest_ = std::min(cheapest_, std::max<std::int64_t>(0, task.op(o).cost));
  }
  std::int64_t evaluate(std::span<const task::FactId> true_facts) override {
    return goal_.unsatisfied(true_facts) == 0 ? 0 : cheapest_;
  }
  [[nodiscard]] bool admissible() const override { return true; }

 private:
  GoalChecker goal_;
  std::int64_t cheapest_ = dead_end;  // no operator: only a goal state can reach the goal
};

class GoalCountHeuristic final : public Heuristic {
 public:
  explicit GoalCountHeuristic(const task::Task& task) : goal_(task) {}
  std::int64_t evaluate(std::span<const task::FactId> true_facts) override { return goal_.unsatisfied(true_facts); }
  // One action may achieve several goals, so the count can exceed the true cost.
  [[nodiscard]] bool admissible() const override { return false; }

 private:
  GoalChecker goal_;
};

}  // namespace

std::unique_ptr<Heuristic> make_blind(const task::Task& task, bool unit_costs) {
  return std::make_unique<BlindHeuristic>(task, unit_costs);
}
std::unique_ptr<Heuristic> make_goalcount(const task::Task& task) {
  return std::make_unique<GoalCountHeuristic>(task);
}

}  // namespace artiplan::search::heuristics
