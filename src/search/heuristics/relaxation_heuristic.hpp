#pragma once
// Common state of the heuristics computed on the delete relaxation: the relaxed task, one exploration and the
// scratch needed to turn a state into the propositions that hold in it, all sized at construction.

#include <memory>
#include <vector>

#include "artiplan/search/heuristic.hpp"
#include "search/heuristics/relaxed_exploration.hpp"
#include "search/heuristics/relaxed_task.hpp"

namespace artiplan::search::heuristics {

class RelaxationHeuristic : public Heuristic {
 protected:
  RelaxationHeuristic(const task::Task& task, bool unit_costs, bool share_effects)
      : RelaxationHeuristic(std::make_shared<const RelaxedTask>(task, unit_costs, share_effects)) {}
  /// On a relaxed task shared with other heuristics (it is only read).
  explicit RelaxationHeuristic(std::shared_ptr<const RelaxedTask> relaxed)
      : shared_(std::move(relaxed)),
        relaxed_(*shared_),
        exploration_(relaxed_, &interrupt_),
        fact_marks_(relaxed_.num_facts()) {
    holding_.reserve(relaxed_.num_props());
  }

  /// Fills holding_ with the propositions true in the state (and starts a new evaluation for the interrupt).
  void load_state(std::span<const task::FactId> true_facts) {
    interrupt_.reset();
    relaxed_.holding_props(true_facts, fact_marks_, holding_);
  }

  std::shared_ptr<const RelaxedTask> shared_;
  const RelaxedTask& relaxed_;
  RelaxedExploration exploration_;
  std::vector<std::uint8_t> fact_marks_;
  std::vector<PropId> holding_;
};

}  // namespace artiplan::search::heuristics
