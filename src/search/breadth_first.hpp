#pragma once
// Breadth-first search, optionally with novelty pruning: with width k > 0 it is IW(k) (states whose novelty
// exceeds k are pruned). The goal test is a parameter, so that serialised IW can ask for "more goals".

#include <functional>

#include "search/engine_base.hpp"
#include "search/novelty.hpp"

namespace artiplan::search::detail {

using GoalTest = std::function<bool(const Word*)>;

class BreadthFirstSearch : public SearchBase {
 public:
  BreadthFirstSearch(const CompiledTask& task, const SuccessorGenerator& generator, const SearchOptions& options,
                     LimitGuard& guard, int width, GoalTest goal);
  /// Searches from `start`; on success, goal_state() is the state reached.
  Outcome run(const Word* start);
  [[nodiscard]] const std::vector<Word>& goal_state() const { return goal_state_; }

 private:
  int width_;
  GoalTest goal_;
  std::vector<Word> goal_state_;
  std::vector<std::uint32_t> changed_;
};

}  // namespace artiplan::search::detail
