#pragma once
// Explicit access to the planner's own state space (packed states, successor generator), for tests and
// embedding programs that want to step through a task.

#include <cstdint>
#include <memory>
#include <vector>

#include "artiplan/task/task.hpp"

namespace artiplan::search {

class StateSpace {
 public:
  using StateId = std::uint32_t;
  explicit StateSpace(const task::Task& task);
  ~StateSpace();
  StateSpace(const StateSpace&) = delete;
  StateSpace& operator=(const StateSpace&) = delete;

  StateId initial_state();
  /// Operators applicable in `state`, found by the successor generator, in increasing id order.
  void applicable_operators(StateId state, std::vector<task::OperatorId>& out) const;
  /// The successor (conditional effects and axioms applied), interned in the registry.
  StateId successor(StateId state, task::OperatorId op);
  /// Every fact that holds in `state` (derived facts included), in increasing id order.
  [[nodiscard]] std::vector<task::FactId> true_facts(StateId state) const;
  [[nodiscard]] bool is_goal(StateId state) const;
  [[nodiscard]] std::size_t num_states() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace artiplan::search
