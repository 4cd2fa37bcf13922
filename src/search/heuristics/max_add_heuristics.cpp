// hmax (admissible) and hadd (informative, not admissible): the goal's cost in the relaxed exploration.

#include "search/heuristics/factories.hpp"
#include "search/heuristics/relaxation_heuristic.hpp"

namespace artiplan::search::heuristics {

namespace {

template <Combine combine>
class CostExplorationHeuristic final : public RelaxationHeuristic {
 public:
  CostExplorationHeuristic(const task::Task& task, bool unit_costs)
      : RelaxationHeuristic(task, unit_costs, /*share_effects=*/true) {}

  std::int64_t evaluate(std::span<const task::FactId> true_facts) override {
    load_state(true_facts);
    const std::int64_t cost = exploration_.run(holding_, relaxed_.operator_costs(), combine);
    if (interrupt_.fired) return 0;
    return cost == unreached ? dead_end : cost;
  }
  [[nodiscard]] bool admissible() const override { return combine == Combine::max; }
};

}  // namespace

std::unique_ptr<Heuristic> make_hmax(const task::Task& task, bool unit_costs) {
  return std::make_unique<CostExplorationHeuristic<Combine::max>>(task, unit_costs);
}
std::unique_ptr<Heuristic> make_hadd(const task::Task& task, bool unit_costs) {
  return std::make_unique<CostExplorationHeuristic<Combine::sum>>(task, unit_costs);
}

}  // namespace artiplan::search::heuristics
